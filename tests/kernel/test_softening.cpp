// Softening elements (law/softening.h, docs/cohesion_flatjoint.md "Softening") against closed forms:
// one bond pulled apart along fixed rays of opening and slip, the force-opening curve against the
// law written out here independently, the dissipated energy against G_c A_b, the external work
// against it; unloading and reloading on the secant; bending; compression; invariances; stability.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "flatjoint.h"
#include "law/softening.h"

using namespace fj;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double R = 1e-3;       // sphere radius [m]
constexpr double L = 2 * R;      // centre distance [m]

Material soft_material(int shape = 1) {
  Material m;
  m.emod = 78e9;
  m.kratio = 2.0;
  m.tensile = 6e6;
  m.cohesion = 12e6;
  m.friction_angle = 30;
  m.friction = 0.5;
  m.radius_multiplier = 1.0;
  m.gap = 0.1 * R;
  m.fracture_energy = 20;
  m.shear_fracture_energy = 100;
  m.softening = shape;
  m.mode_mix_exponent = 1.5;
  return m;
}

// One bond, body 1 at the origin, body 2 moved in the x-y plane so that the bond's own kinematics
// sees exactly the opening u and the slip s asked for (no spins): the interface frame turns with
// the line of centres, whose angle phi a slip increment ds changes by 2 asin(ds / (r_old + r_new)).
struct Pull {
  Material m;
  Layout layout{2, 8};
  std::vector<double> h;
  Pair p;
  BondParams bp;
  double u = 0, s = 0, phi = 0;
  long step = 0;
  // the pull so far: the agent's work on body 2 (trapezoid), fracture and friction energy, forces
  double work = 0, fracture = 0, fracture_I = 0, fracture_II = 0, friction = 0;
  Result last;

  explicit Pull(const Material& mat, int nr = 2, int nal = 8) : m(mat), layout(nr, nal) {
    h.assign(history_size(layout, true), 0.0);
    p.x1 = Vec3::Zero();
    p.x2 = Vec3(L, 0, 0);
    p.w1 = p.w2 = Vec3::Zero();
    p.r1 = p.r2 = R;
    bp = make_params(m, R, R);
    install(view(), layout, p, m.tensile, m.cohesion);
    last = evaluate(state(), p, bp, layout);
  }
  BondView view() { return BondView(h.data()); }
  ConstBondView state() const { return ConstBondView(h.data()); }
  // moves to opening u_new and slip s_new, one kernel step
  const Result& to(double u_new, double s_new) {
    const double r_old = L + u, r_new = L + u_new;
    phi += 2 * std::asin((s_new - s) / (r_old + r_new));
    const Vec3 x_old = p.x2;
    p.x2 = r_new * Vec3(std::cos(phi), std::sin(phi), 0);
    const Result r = advance(view(), p, bp, layout, 1e-8, ++step, Energy::kCompute);
    work -= 0.5 * (last.force2 + r.force2).dot(p.x2 - x_old);
    fracture += r.released;
    fracture_I += r.fracture_I;
    fracture_II += r.fracture_II;
    friction += r.friction;
    u = u_new;
    s = s_new;
    last = r;
    return last;
  }
  double shear_force() const {  // on body 2, along the frame's t1 (its slip direction)
    return last.force2.dot(Vec3(-std::sin(phi), std::cos(phi), 0));
  }
};

double bond_area() { return kPi * R * R; }

// The law of a ray written out from its definition (docs/cohesion_flatjoint.md "Softening"), not
// from the code under test: a ray of slip angle theta (s / u = tan theta) meets the truncated
// Mohr-Coulomb envelope at lambda_0, dissipates the Benzeggagh-Kenane energy of its mix.
struct RayLaw {
  double kn, ks, delta0, gc, mix, cos_t, sin_t, scale;  // scale: delta per unit displacement along the ray
  RayLaw(const Material& m, double theta) {
    kn = m.emod / L;
    ks = kn / m.kratio;
    cos_t = std::cos(theta);
    sin_t = std::sin(theta);
    if (std::fabs(cos_t) < 1e-15) cos_t = 0;
    const double tan_phi = std::tan(m.friction_angle * kPi / 180);
    const double lt = cos_t > 0 ? m.tensile / (kn * cos_t) : HUGE_VAL;
    const double ls = m.cohesion / (ks * sin_t + kn * cos_t * tan_phi);
    const double lambda0 = std::min(lt, ls);
    scale = std::sqrt(cos_t * cos_t + ks / kn * sin_t * sin_t);
    delta0 = lambda0 * scale;
    mix = ks * sin_t * sin_t / (kn * cos_t * cos_t + ks * sin_t * sin_t);
    gc = m.fracture_energy + (m.shear_fracture_energy - m.fracture_energy) * std::pow(mix, m.mode_mix_exponent);
  }
  double linear_damage(double delta) const {
    const double df = 2 * gc / (kn * delta0);
    if (delta <= delta0) return 0;
    if (delta >= df) return 1;
    return df * (delta - delta0) / (delta * (df - delta0));
  }
  double exponential_damage(double delta) const {
    const double rho = law::kExponentialResidual;
    const double ds = (gc - 0.5 * kn * delta0 * delta0) / (kn * delta0 * (1 - rho));
    if (delta <= delta0) return 0;
    if (delta >= delta0 + std::log(1 / rho) * ds) return 1;
    return 1 - delta0 * std::exp(-(delta - delta0) / ds) / delta;
  }
  double end() const {  // effective opening past the separation of both shapes
    const double ds = (gc - 0.5 * kn * delta0 * delta0) / (kn * delta0 * (1 - law::kExponentialResidual));
    return std::max(2 * gc / (kn * delta0), delta0 + std::log(1 / law::kExponentialResidual) * ds) * 1.05;
  }
};

struct PullResult {
  double worst_force = 0;  // largest |F - law| / peak force over the pull
  double fracture = 0, fracture_I = 0, fracture_II = 0, work = 0, friction = 0;
  int separated = 0;
};

// Pulls a bond along the ray theta in n steps past its separation, checking every step's forces.
PullResult pull_along(const Material& m, double theta, int n) {
  const RayLaw law(m, theta);
  Pull b(m);
  const double along_end = law.end() / law.scale;
  const double area = bond_area();
  const double peak = law.kn * law.delta0 * area / law.scale;  // of the order of the peak force
  PullResult out;
  for (int k = 1; k <= n; ++k) {
    const double a = along_end * k / n;
    const double u = a * law.cos_t, s = a * law.sin_t;
    const Result& r = b.to(u, s);
    const double delta = a * law.scale;
    const double d = m.softening == 2 ? law.exponential_damage(delta) : law.linear_damage(delta);
    const double fn = (1 - d) * law.kn * u * area, fs = -(1 - d) * law.ks * s * area;
    out.worst_force = std::max(out.worst_force, std::max(std::fabs(r.normal_force - fn), std::fabs(b.shear_force() - fs)) / peak);
  }
  out.fracture = b.fracture;
  out.fracture_I = b.fracture_I;
  out.fracture_II = b.fracture_II;
  out.work = b.work;
  out.friction = b.friction;
  out.separated = b.state().separated_elements();
  return out;
}

}  // namespace

TEST_CASE("softening: pulled along a ray, the bond follows the law and dissipates G_c A_b", "[softening]") {
  const double deg = kPi / 180;
  for (int shape : {1, 2}) {
    for (double theta : {0.0, 30 * deg, 45 * deg, 60 * deg, 90 * deg}) {
      const Material m = soft_material(shape);
      const RayLaw law(m, theta);
      INFO("shape " << shape << ", slip angle " << theta / deg << " deg, mix " << law.mix << ", G_c " << law.gc);
      const PullResult r = pull_along(m, theta, 4000);
      CHECK(r.separated == 16);
      CHECK(r.worst_force < 1e-9);                                      // the force-opening curve is the law
      CHECK(r.fracture == Approx(law.gc * bond_area()).epsilon(1e-10));  // the ledger: G_c A_b
      CHECK(r.fracture_II == Approx(law.mix * law.gc * bond_area()).epsilon(1e-10).margin(1e-18));
      CHECK(r.fracture_I + r.fracture_II == Approx(r.fracture).epsilon(1e-12));
      CHECK(r.friction < 1e-12 * r.fracture);  // (the damaged part is open or unstressed on these rays)
      CHECK(r.work == Approx(r.fracture).epsilon(2e-5));  // the external work: the trapezoid's error below
    }
  }
}

TEST_CASE("softening: the external work is G_c A_b within the trapezoid's error, second order in the step",
          "[softening]") {
  // The agent's work by the trapezoidal rule over n steps of length h along the ray (h = end / n): the
  // integrand g(a) = (1 - D) k_ray A a is linear between the onset and the separation, so the rule is
  // exact but for the two kinks, each at most J h^2 / 8 for a jump J in slope (order 2 in the step);
  // the exponential law adds its cut, a jump of rho k_ray A delta_0 / scale: at most half of it times h.
  const double area = bond_area();
  for (int shape : {1, 2})
    for (double theta : {0.0, 45 * kPi / 180}) {
      const Material m = soft_material(shape);
      const RayLaw law(m, theta);
      const double k_ray = (law.kn * law.cos_t * law.cos_t + law.ks * law.sin_t * law.sin_t) * area;
      const double df = 2 * law.gc / (law.kn * law.delta0);
      const double ds = (law.gc - 0.5 * law.kn * law.delta0 * law.delta0) /
                        (law.kn * law.delta0 * (1 - law::kExponentialResidual));
      const double d0 = law.delta0 / law.scale;  // onset along the ray [m]
      for (int n : {1000, 2000, 4000}) {
        const double h = law.end() / law.scale / n;
        const double kinks = shape == 1 ? k_ray * (df / (df - law.delta0) + law.delta0 / (df - law.delta0))
                                        : k_ray * (1 + 2 * law.delta0 / ds);
        const double bound = kinks * h * h / 8 + (shape == 2 ? 0.5 * law::kExponentialResidual * k_ray * d0 * h : 0.0);
        const double err = std::fabs(pull_along(m, theta, n).work - law.gc * area);
        INFO("shape " << shape << " theta " << theta << " n " << n << ": |W - G_c A| / G_c A = " << err / (law.gc * area)
                      << ", bound " << bound / (law.gc * area));
        CHECK(err <= bound);
      }
    }
}

TEST_CASE("softening: unloading and reloading follow the damaged secant and dissipate nothing", "[softening]") {
  const Material m = soft_material(1);
  const RayLaw law(m, 0);
  Pull b(m);
  const double area = bond_area(), df = 2 * law.gc / (law.kn * law.delta0);
  const double u_half = law.delta0 + 0.5 * (df - law.delta0);
  const int n = 2000;
  for (int k = 1; k <= n; ++k) b.to(u_half * k / n, 0);
  const double d_half = law.linear_damage(u_half), dissipated = b.fracture;
  CHECK(dissipated > 0);
  CHECK(b.state().softening() == 16);
  for (int k = n - 1; k >= -n / 4; --k) {  // unload past zero into compression, then reload
    const double u = u_half * k / n;
    const Result& r = b.to(u, 0);
    const double secant = u > 0 ? (1 - d_half) * law.kn * u * area : law.kn * u * area;  // closed faces: full k_n
    CHECK(r.normal_force == Approx(secant).epsilon(1e-9).margin(1e-12 * law.kn * law.delta0 * area));
  }
  for (int k = -n / 4; k <= n; ++k) {
    const double u = u_half * k / n;
    const Result& r = b.to(u, 0);
    const double secant = u > 0 ? (1 - d_half) * law.kn * u * area : law.kn * u * area;
    CHECK(r.normal_force == Approx(secant).epsilon(1e-9).margin(1e-12 * law.kn * law.delta0 * area));
  }
  CHECK(b.fracture == Approx(dissipated).epsilon(1e-12));  // nothing more on the secant
  for (int k = 1; k <= 2 * n; ++k) b.to(u_half + (1.05 * df - u_half) * k / (2 * n), 0);  // the envelope again
  CHECK(b.state().separated_elements() == 16);
  CHECK(b.fracture == Approx(law.gc * area).epsilon(1e-10));
}

TEST_CASE("softening: bending softens the elements one after the other across the disc", "[softening]") {
  const Material m = soft_material(1);
  Pull b(m);
  const int n = b.layout.size();
  std::vector<long> onset(n, -1);
  const double dtheta = 2e-7, dt = 1e-6;  // rad per step about t2: elements at t1 < 0 open
  b.p.w2 = Vec3(0, 0, dtheta / dt);       // t2 = n x t1 = z
  double stiffness_first = 0, stiffness_end = 0;  // M / theta
  int most_softening = 0;
  for (int k = 1; k <= 8000; ++k) {
    const Result r = advance(b.view(), b.p, b.bp, b.layout, dt, k, Energy::kCompute);
    b.fracture += r.released;
    const ConstBondView st = b.state();
    for (int e = 0; e < n; ++e)
      if (onset[e] < 0 && ((st.tension_mask() | st.shear_mask()) >> e & 1u)) onset[e] = k;
    most_softening = std::max(most_softening, st.softening());
    stiffness_end = std::fabs(r.moment2.z()) / (k * dtheta);
    if (k == 1) stiffness_first = stiffness_end;
  }
  // an element farther on the opening side (smaller t1 coordinate) softens no later
  int ordered = 0, pairs = 0;
  for (int e1 = 0; e1 < n; ++e1)
    for (int e2 = 0; e2 < n; ++e2) {
      const double c1 = b.layout[e1].centroid.x(), c2 = b.layout[e2].centroid.x();
      if (c1 < 0 && c1 < c2 - 1e-12 && onset[e1] > 0) {
        ++pairs;
        ordered += onset[e2] < 0 || onset[e1] <= onset[e2];
      }
    }
  INFO("element onsets: " << ::Catch::Detail::stringify(onset));
  CHECK(pairs > 10);
  CHECK(ordered == pairs);
  CHECK(most_softening >= 4);  // several elements soften at once, at different damage
  // the opening half softens away: the bending stiffness falls towards the closed half's, k_n I / 2
  INFO("M / theta: " << stiffness_first << " at the start, " << stiffness_end << " at the end");
  CHECK(stiffness_end < 0.8 * stiffness_first);
  CHECK(stiffness_end > 0.45 * stiffness_first);
  CHECK(b.fracture > 0);
}

TEST_CASE("softening under compression: the cohesion softens to Coulomb friction on the crack faces", "[softening]") {
  const Material m = soft_material(1);
  const double kn = m.emod / L, ks = kn / m.kratio, area = bond_area(), tan_phi = std::tan(30 * kPi / 180);
  const double sigma = -20e6, u = sigma / kn;  // 20 MPa of compression
  Pull b(m);
  for (int k = 1; k <= 200; ++k) b.to(u * k / 200, 0);
  const double tau0 = m.cohesion - sigma * tan_phi;  // the Mohr-Coulomb line there
  const double s0 = tau0 / ks;
  double peak = 0, at_onset = 0;
  for (int k = 1; k <= 20000; ++k) {
    const double before = -b.shear_force();
    b.to(u, 40 * s0 * k / 20000);
    if (at_onset == 0 && b.state().softening() > 0) at_onset = before;
    peak = std::max(peak, -b.shear_force());
  }
  // the elements start to soften on the Mohr-Coulomb line (to the step's resolution, 1/500 of s_0);
  // the friction of the damaged parts then adds to the softening cohesion (Alfano and Sacco 2006)
  INFO("peak shear force " << peak / (tau0 * area) << " x the Mohr-Coulomb onset");
  CHECK(at_onset == Approx(tau0 * area).epsilon(3e-3));
  CHECK(-b.shear_force() == Approx(m.friction * -sigma * area).epsilon(1e-9));  // then pure Coulomb friction
  CHECK(b.last.normal_force == Approx(sigma * area).epsilon(1e-12));  // the faces in contact carry k_n u
  CHECK(b.state().separated_elements() == 16);
  // the energy ledger balances: work = fracture + friction + what the bond holds (to the trapezoid's error)
  CHECK(b.work == Approx(b.fracture + b.friction + b.last.stored).epsilon(1e-4));
  // the fracture energy is that of pure shear scaled with the strength, G_II (tau_0 / c)^2, less what the
  // damaged part holds in the area it gains
  CHECK(b.fracture < m.shear_fracture_energy * (tau0 / m.cohesion) * (tau0 / m.cohesion) * area);
  CHECK(b.fracture > 0.8 * m.shear_fracture_energy * (tau0 / m.cohesion) * (tau0 / m.cohesion) * area);
}

TEST_CASE("softening: an undamped pair oscillating in the softening range keeps its energy less the dissipated",
          "[softening][energy]") {
  // body 2 (mass M) free along the line of centres, body 1 fixed, velocity Verlet at 0.9 of the intact
  // bond's critical step sqrt(M / (k_n A)). The bond is opened to 30 % of its softening branch, then
  // held by a constant force of 0.7 of its traction there and released with a push: it reaches the
  // law again (the damage grows, dissipating) and oscillates on the damaged secant, open throughout.
  // The energy E = kinetic + stored + dissipated - the force's work keeps its mean: no drift.
  for (int shape : {1, 2}) {
    const Material m = soft_material(shape);
    Pull b(m);
    const double kn = m.emod / L, area = bond_area(), mass = 2500 * 4.0 / 3.0 * kPi * R * R * R;
    const double dt = 0.9 * std::sqrt(mass / (kn * area));
    const RayLaw law(m, 0);
    const double u1 = law.delta0 + 0.3 * (2 * law.gc / (kn * law.delta0) - law.delta0);
    for (int k = 1; k <= 2000; ++k) b.to(u1 * k / 2000, 0);
    const double d_start = b.state().damage(0, 16), fext = -0.7 * b.last.force2.x();
    double x = u1, v = 0.02 * u1 * std::sqrt(kn * area / mass), f = b.last.force2.x() + fext, dissipated = 0;
    const double e0 = 0.5 * mass * v * v + b.last.stored;
    const int n = 100000;
    double first = 0, last = 0, vibration = 0;
    for (int k = 1; k <= n; ++k) {
      v += 0.5 * dt * f / mass;
      x += dt * v;
      b.p.x2 = Vec3(L + x, 0, 0);
      const Result r = advance(b.view(), b.p, b.bp, b.layout, dt, b.step++, Energy::kCompute);
      dissipated += r.released;
      f = r.force2.x() + fext;
      v += 0.5 * dt * f / mass;
      const double e = 0.5 * mass * v * v + r.stored + dissipated - fext * (x - u1);
      vibration = std::max(vibration, 0.5 * mass * v * v);
      (k <= n / 10 ? first : last) += k <= n / 10 || k > n - n / 10 ? e / (n / 10) : 0.0;
    }
    INFO("shape " << shape << ": D " << d_start << " -> " << b.state().damage(0, 16) << ", dissipated "
                  << dissipated / vibration << ", mean energy drift " << (last - first) / vibration
                  << " of the vibration's kinetic energy");
    CHECK(b.state().softening() == 16);  // still open, still softening
    CHECK(b.state().damage(0, 16) > d_start);
    CHECK(dissipated > 0.01 * vibration);
    CHECK(std::fabs(last - first) < 1e-5 * vibration);
    CHECK(std::fabs(first - e0) < 0.05 * vibration);  // Verlet's bounded error, of the order of (omega dt)^2
  }
}

TEST_CASE("softening: the swapped pair and a rigid rotation give the same softening", "[softening][invariance]") {
  const Material m = soft_material(1);
  const RayLaw law(m, 0);
  const double df = 2 * law.gc / (law.kn * law.delta0);
  // a bond opened into softening at a slip angle, then turned rigidly by 1.3 rad about an oblique axis
  Pull a(m);
  const int n = 800;
  for (int k = 1; k <= n; ++k) a.to(0.6 * df * k / n, 0.2 * df * k / n);
  // the same pair with the bodies swapped: body 1 moves, forces equal and opposite
  Layout layout(2, 8);
  std::vector<double> h(history_size(layout, true), 0.0);
  Pair q;
  q.x1 = Vec3(L, 0, 0);
  q.x2 = Vec3::Zero();
  q.w1 = q.w2 = Vec3::Zero();
  q.r1 = q.r2 = R;
  install(BondView(h.data()), layout, q, m.tensile, m.cohesion);
  Pull path(m);
  Result rs;
  for (int k = 1; k <= n; ++k) {
    path.to(0.6 * df * k / n, 0.2 * df * k / n);
    q.x1 = path.p.x2;
    rs = advance(BondView(h.data()), q, a.bp, layout, 1e-8, k, Energy::kCompute);
  }
  CHECK((rs.force1 - a.last.force2).norm() < 1e-9 * a.last.force2.norm());
  CHECK((rs.force2 - a.last.force1).norm() < 1e-9 * a.last.force2.norm());
  CHECK(ConstBondView(h.data()).softening() == a.state().softening());
  CHECK(ConstBondView(h.data()).damage(3, 16) == Approx(a.state().damage(3, 16)).epsilon(1e-9));
  // rigid rotation of the softened pair: both bodies turned by the same spin, step by step
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  const double angle = 1.3, dt = 1e-6;
  const int turns = 2000;
  const Eigen::AngleAxisd step(angle / turns, axis);
  Pull r = a;
  r.p.w1 = r.p.w2 = axis * (angle / turns / dt);
  Result rr;
  double released = 0;
  for (int k = 1; k <= turns; ++k) {
    r.p.x2 = step * r.p.x2;
    rr = advance(r.view(), r.p, r.bp, r.layout, dt, n + k, Energy::kCompute);
    released += rr.released;
  }
  const Eigen::AngleAxisd whole(angle, axis);
  CHECK((rr.force2 - whole * a.last.force2).norm() < 1e-6 * a.last.force2.norm());
  CHECK(released < 1e-9 * a.fracture);  // a rigid turn damages nothing (but round-off)
  CHECK(r.state().damage(3, 16) == Approx(a.state().damage(3, 16)).epsilon(1e-9));
}

TEST_CASE("softening: no NaN at zero opening, zero stress or a vanishing interface", "[softening]") {
  const Material m = soft_material(1);
  Pull b(m);
  const RayLaw law(m, 0);
  for (int k = 1; k <= 400; ++k) b.to(2 * law.delta0 * k / 400, 0);  // into softening
  b.to(0, 0);  // back to zero opening and zero slip exactly: zero stress in every element
  CHECK(std::isfinite(b.last.normal_force));
  CHECK(b.last.normal_force == 0);
  CHECK(b.state().softening() == 16);
  // the ray of a stress-free point: no onset, no NaN
  const law::Ray ray = law::ray_of(0, 0, 3.9e13, 1.95e13, 6e6, 12e6, 0.5);
  CHECK(ray.e2 == 0);
  CHECK(!ray.stressed());
  CHECK(!(ray.delta0(3.9e13) < HUGE_VAL));
  CHECK(std::isfinite(ray.gc(law::softening_law(m))));
  // a bond of a tiny interface (lambda 1e-6): finite forces and energies through its softening
  Material tiny = m;
  tiny.radius_multiplier = 1e-6;
  Pull t(tiny);
  for (int k = 1; k <= 800; ++k) t.to(1.2 * (2 * law.gc / (law.kn * law.delta0)) * k / 800, 0);
  CHECK(std::isfinite(t.fracture));
  CHECK(t.fracture == Approx(law.gc * kPi * 1e-12 * R * R).epsilon(1e-9));
}

TEST_CASE("softening: the largest L without snap-back, pure modes in closed form", "[softening]") {
  Material m = soft_material(1);
  const double tan_phi = std::tan(m.friction_angle * kPi / 180);
  law::SofteningLaw s = law::softening_law(m);
  s.eta = 1;
  s.g2 = s.g1;  // one fracture energy: the largest onset energy sigma^2 + K* tau^2 of the envelope decides,
                // at one of its corners (a convex function on each segment): pure shear, the corner, pure tension
  const double t = m.tensile, c = m.cohesion;
  const double tau_corner = c - t * tan_phi;
  const double most = std::max({m.kratio * c * c, t * t + m.kratio * tau_corner * tau_corner, t * t});
  CHECK(law::largest_length(s, m.emod, m.kratio, tan_phi, t, c) == Approx(2 * m.emod * s.g1 / most).epsilon(1e-9));
  // a shear energy far above: pure tension decides, 2 E* G_I / t^2
  s.g2 = 1e4 * s.g1;
  CHECK(law::largest_length(s, m.emod, m.kratio, tan_phi, t, c) == Approx(2 * m.emod * s.g1 / (t * t)).epsilon(1e-9));
  // a tensile energy far above: pure shear decides, 2 E* G_II / (K* c^2)
  s.g2 = 20;
  s.g1 = 1e4 * s.g2;
  CHECK(law::largest_length(s, m.emod, m.kratio, tan_phi, t, c) ==
        Approx(2 * m.emod * s.g2 / (m.kratio * c * c)).epsilon(1e-9));
  // no strength, nothing to soften
  CHECK(!(law::largest_length(s, m.emod, m.kratio, tan_phi, 0, c) < HUGE_VAL));
  // the law is stable on every ray just below it, and not on some just above
  const law::SofteningLaw sl = law::softening_law(m);
  const double lmax = law::largest_length(sl, m.emod, m.kratio, tan_phi, t, c);
  for (double f : {0.999, 1.001}) {
    const double kn = m.emod / (f * lmax);
    int unstable = 0;
    for (int k = 0; k <= 2000; ++k) {  // onset points on the Mohr-Coulomb line, then on the cut-off
      const double sig = t * k / 2000.0, tau_mc = c - sig * tan_phi, tau_cut = tau_corner * k / 2000.0;
      for (const auto& pt : {std::make_pair(sig, tau_mc), std::make_pair(t, tau_cut)}) {
        const law::Ray ray = law::ray_of(pt.first, pt.second, kn, kn / m.kratio, t, c, tan_phi);
        unstable += ray.stressed() && !law::Softening(ray, sl).stable();
      }
    }
    INFO("L = " << f << " x " << lmax << " m");
    if (f < 1) CHECK(unstable == 0);
    else CHECK(unstable > 0);
  }
}

TEST_CASE("softening: the division-free growth test agrees with the law's damage", "[softening]") {
  // may_grow(ray, law, D) against Softening(ray, law).damage(load) > D on random rays, damages and energies,
  // both shapes and mixed-mode exponents (the linear law with eta = 1 and compressed rays take the
  // division-free form): never a growth missed by more than round-off
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0, missed = 0;
  for (int k = 0; k < 200000; ++k) {
    law::SofteningLaw sl{1 + 40 * u(rng), 1 + 200 * u(rng), k % 3 ? 1.0 : 0.5 + 2 * u(rng),
                         k % 5 ? law::Shape::kLinear : law::Shape::kExponential};
    const double kn = 3.9e13 * (0.5 + u(rng)), sigma = 12e6 * (u(rng) - 0.2), tau = 10e6 * u(rng);
    const law::Ray ray = law::ray_of(sigma, tau, kn, kn / 2, 6e6, 12e6, 0.577);
    if (!ray.stressed()) continue;
    const law::Softening s(ray, sl);
    if (!s.stable()) continue;
    const double d = u(rng), grown = s.damage(ray.load);
    ++checked;
    if (grown > d * (1 + 1e-12) + 1e-15 && !law::Softening::may_grow(ray, sl, d)) ++missed;
  }
  CHECK(checked > 50000);
  CHECK(missed == 0);
}
