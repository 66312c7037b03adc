// Flat-joint kernel against closed forms (docs/cohesion_flatjoint.md; Potyondy 2012).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "flatjoint.h"

using namespace fj;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double R = 1e-3;  // sphere radius [m]

Material glassy() {
  Material m;
  m.emod = 78e9;
  m.kratio = 2.0;
  m.tensile = 6e6;
  m.cohesion = 60e6;
  m.friction_angle = 30;
  m.friction = 0.5;
  m.radius_multiplier = 1.0;
  m.gap = 0.1 * R;
  return m;
}

struct Bond {
  Pair p;
  Vec3 v1 = Vec3::Zero(), v2 = Vec3::Zero();  // sphere velocities: advance() moves the centres
  BondParams bp;
  Layout layout;
  std::vector<double> h;
  long step = 0;

  explicit Bond(const Material& m, int nr = 2, int nal = 8, Vec3 axis = Vec3::UnitX())
      : layout(nr, nal), h(history_size(layout), 0.0) {
    p.x1 = Vec3::Zero();
    p.x2 = 2 * R * axis.normalized();
    p.w1 = p.w2 = Vec3::Zero();
    p.r1 = p.r2 = R;
    bp = make_params(m, R, R);
    install(view(), layout, p, m.tensile, m.cohesion);
  }
  Result advance(double dt) {
    p.x1 += v1 * dt;
    p.x2 += v2 * dt;
    return fj::advance(view(), p, bp, layout, dt, ++step, Energy::kCompute);
  }
  Result peek() const {
    return evaluate(state(), p, bp, layout);
  }
  BondView view() { return BondView(h.data()); }
  ConstBondView state() const { return ConstBondView(h.data()); }
  Vec3 n() const { return (p.x2 - p.x1).normalized(); }
};

double area() { return kPi * R * R; }

bool close(const Vec3& a, const Vec3& b, double rel) {
  return (a - b).norm() <= rel * std::max(1e-300, std::max(a.norm(), b.norm()));
}

}  // namespace

TEST_CASE("unit layout integrates the disc exactly", "[layout]") {
  for (int nr : {1, 2, 4}) {
    for (int nal : {1, 3, 8}) {
      Layout l(nr, nal);
      double a = 0, ixx = 0, iyy = 0, ixy = 0;
      Vec2 s = Vec2::Zero();
      for (int e = 0; e < l.size(); ++e) {
        a += l[e].area;
        s += l[e].first_moment;
        ixx += l[e].ixx;
        iyy += l[e].iyy;
        ixy += l[e].ixy;
      }
      CHECK(a == Approx(kPi).epsilon(1e-13));
      CHECK(s.norm() == Approx(0).margin(1e-13));
      CHECK(ixx == Approx(kPi / 4).epsilon(1e-13));
      CHECK(iyy == Approx(kPi / 4).epsilon(1e-13));
      CHECK(ixy == Approx(0).margin(1e-13));
    }
  }
}

TEST_CASE("layout limits are reported with the keyword", "[layout]") {
  CHECK(Layout::check(2, 8).empty());
  CHECK(Layout::check(0, 8) == "fj_nr 0: allowed 1..8");
  CHECK(Layout::check(2, 33) == "fj_nal 33: allowed 1..32");
  CHECK(Layout::check(8, 32) == "fj_nr x fj_nal = 256: allowed at most " +
                                   std::to_string(Layout::kMaxElements) + " elements");
  CHECK_THROWS_AS(Layout(0, 1), std::invalid_argument);
}

TEST_CASE("intact bond: normal force k_n A du", "[elastic]") {
  Bond b(glassy());
  for (double du : {1e-9, -2e-9}) {
    b.p.x2 = Vec3(2 * R + du, 0, 0);
    const Result r = b.peek();
    const double expected = b.bp.kn * area() * (b.p.x2.x() - 2 * R);  // F_n = k_n A du
    CHECK(r.normal_force == Approx(expected).epsilon(1e-12));
    CHECK(r.force2.x() == Approx(-expected).epsilon(1e-12));
    CHECK(close(r.force1, -r.force2, 1e-15));
  }
}

TEST_CASE("intact bond: shear force k_s A du", "[elastic]") {
  Bond b(glassy());
  const double dt = 1e-8, v = 0.05;  // du = 5e-10 m
  b.v2 = Vec3(0, 0, v);
  const Result r = b.advance(dt);
  CHECK(r.force2.z() == Approx(-b.bp.ks * area() * v * dt).epsilon(1e-12));  // F_s = k_s A du
  // the line of centres turned by du/d = 2.5e-7 rad: the normal takes that share, no more
  CHECK(r.force2.x() == Approx(0).margin(1e-6 * r.force2.norm()));
}

TEST_CASE("intact bond: bending moment k_n (pi R^4/4) theta", "[elastic]") {
  for (auto lay : {std::pair<int, int>{2, 8}, {1, 3}, {4, 4}}) {
    Bond b(glassy(), lay.first, lay.second);
    const double dt = 1e-8, w = 0.01;  // theta = 1e-10 rad about y
    b.p.w2 = Vec3(0, w, 0);
    b.v2 = (0.5 * b.p.x2.x()) * b.p.w2.cross(Vec3::UnitX());  // keep the interface centre still
    const Result r = b.advance(dt);
    const double expected = b.bp.kn * kPi * std::pow(R, 4) / 4 * w * dt;
    CHECK(r.moment2.y() == Approx(-expected).epsilon(1e-10));
    CHECK(std::fabs(r.moment2.z()) < 1e-10 * expected);
    CHECK(r.force2.norm() < 1e-6 * b.bp.kn * area() * R * w * dt);
  }
}

TEST_CASE("intact bond: twisting moment, layout closed form and refinement", "[elastic]") {
  for (auto lay : {std::pair<int, int>{1, 4}, {2, 8}, {4, 4}, {1, 16}}) {
    Bond b(glassy(), lay.first, lay.second);
    const double dt = 1e-8, w = 0.01;
    b.p.w2 = Vec3(w, 0, 0);
    const Result r = b.advance(dt);
    // layout's own closed form: M_t = k_s R_b^4 sum_e A_e |c_e|^2 theta (shear lumped at centroids)
    const double layout_form = b.bp.ks * std::pow(R, 4) * b.layout.lumped_polar_moment() * w * dt;
    CHECK(r.moment2.x() == Approx(-layout_form).epsilon(1e-10));
  }
  // refinement of the layout converges to the continuum k_s (pi R^4 / 2) theta
  double previous_error = 1.0;
  for (int k = 1; k <= 16; k *= 2) {
    const double error = 1.0 - Layout(k, 4 * k).lumped_polar_moment() / (kPi / 2);
    CHECK(error > 0);
    CHECK(error < previous_error);
    previous_error = error;
  }
  CHECK(previous_error < 0.005);  // 16 x 64 elements: within 0.5 %
}

TEST_CASE("pure tension fails every element together at F = t A", "[failure]") {
  Material m = glassy();
  Bond b(m);
  const double du_fail = m.tensile / b.bp.kn;
  b.p.x2.x() = 2 * R + du_fail * (1 - 1e-9);
  Result r = b.advance(1e-9);
  CHECK(r.new_tension == 0);
  CHECK(r.normal_force == Approx(m.tensile * area()).epsilon(1e-8));
  b.p.x2.x() = 2 * R + du_fail * (1 + 1e-9);
  r = b.advance(1e-9);
  CHECK(r.new_tension == 16);
  CHECK(b.state().failed_tension() == 16);
  CHECK(r.force2.norm() == 0.0);
  CHECK(b.state().step_first_failure() == 2);
  CHECK(r.released == Approx(0.5 * m.tensile * m.tensile / b.bp.kn * area()).epsilon(1e-6));
}

TEST_CASE("bending fails the outer elements first, leaving a partly damaged bond", "[failure]") {
  Material m = glassy();
  m.cohesion = 1e12;  // shear cannot interfere
  Bond b(m);
  double max_cy = 0;  // outermost element centroid along t2 (bending about t1 = y)
  for (int e = 0; e < b.layout.size(); ++e) max_cy = std::max(max_cy, b.layout[e].centroid.y());
  // first failure when k_n theta c_y R_b = t; M = k_n I theta
  const double theta_f = m.tensile / (b.bp.kn * max_cy * R);
  const double m_pred = b.bp.kn * kPi * std::pow(R, 4) / 4 * theta_f;
  const int steps = 2000;
  const double dt = 1e-8, w = 1.5 * theta_f / (steps * dt);
  b.p.w2 = Vec3(0, w, 0);
  b.v2 = R * b.p.w2.cross(Vec3::UnitX());
  double m_at_failure = 0;
  Result r;
  int s = 0;
  for (; s < steps; ++s) {
    const double m_before = std::fabs(r.moment2.y());
    r = b.advance(dt);
    if (r.new_tension > 0) {
      m_at_failure = m_before;
      break;
    }
  }
  REQUIRE(s < steps);
  CHECK(m_at_failure == Approx(m_pred).epsilon(2.0 / steps));
  CHECK(r.new_tension == 2);  // the two outer sectors astride the t2 axis
  CHECK(b.state().bonded_elements(b.layout) == 14);
}

TEST_CASE("shear under compression fails at tau = c + sigma_c tan(phi), then slides at mu", "[failure]") {
  Material m = glassy();
  m.cohesion = 5e6;
  Bond b(m);
  const double sigma_c = 20e6;
  b.p.x2.x() = 2 * R - sigma_c / b.bp.kn;  // uniform compression
  b.advance(1e-9);
  const double tau_f = m.cohesion + sigma_c * std::tan(m.friction_angle * kPi / 180);
  const double du_f = tau_f / b.bp.ks;
  const int steps = 1000;
  const double dt = 1e-8, v = 1.2 * du_f / (steps * dt);
  b.v2 = Vec3(0, v, 0);
  double tau_at_failure = 0;
  Result r;
  int s = 0;
  for (; s < steps; ++s) {
    const double tau_before = r.force2.y() / area();
    r = b.advance(dt);
    if (r.new_shear > 0) {
      tau_at_failure = std::fabs(tau_before);
      break;
    }
  }
  REQUIRE(s < steps);
  CHECK(r.new_shear == 16);
  CHECK(tau_at_failure == Approx(tau_f).epsilon(1.5 / steps));
  // sliding: |F_s| = mu |F_n|
  for (int k = 0; k < 50; ++k) r = b.advance(dt);
  const Vec3 n = b.n(), tangential = r.force2 - r.force2.dot(n) * n;
  CHECK(tangential.norm() == Approx(m.friction * std::fabs(r.normal_force)).epsilon(1e-9));
  CHECK(r.friction > 0);
  // no tension afterwards
  b.v2.setZero();
  b.p.x2.x() = 2 * R + 1e-8;
  r = b.advance(dt);
  CHECK(r.force2.norm() == 0.0);
}

TEST_CASE("elastic load-unload cycle returns the work put in", "[energy]") {
  Material m = glassy();
  m.tensile = m.cohesion = 1e12;
  Bond b(m);
  const int steps = 400;
  const double dt = 1e-8;
  const Vec3 v(2e-3, 1e-3, -1.5e-3), w(0.3, -0.2, 0.4);
  double work = 0, peak_stored = 0, peak_work = 0;
  for (int s = 0; s < 2 * steps; ++s) {
    const double sign = s < steps ? 1.0 : -1.0;
    b.v2 = sign * v;
    b.p.w2 = sign * w;
    const Result before = b.peek();
    const Result after = b.advance(dt);  // moves sphere 2 by v2 dt
    // trapezoidal work of the external agent on body 2 (force and moment about its centre)
    const Vec3 f = 0.5 * (before.force2 + after.force2), t = 0.5 * (before.torque2 + after.torque2);
    work -= f.dot(b.v2 * dt) + t.dot(b.p.w2 * dt);
    if (s == steps - 1) {
      peak_stored = after.stored;
      peak_work = work;
    }
  }
  CHECK(peak_stored > 0);
  CHECK(peak_work == Approx(peak_stored).epsilon(1e-3));
  const Result end = b.peek();
  CHECK(std::fabs(work) < 1e-6 * peak_stored);
  CHECK(end.stored < 1e-8 * peak_stored);
}

TEST_CASE("swapping the two spheres gives equal and opposite forces", "[invariance]") {
  Material m = glassy();
  Bond a(m), s(m);
  s.p.x1 = Vec3(2 * R, 0, 0);
  s.p.x2 = Vec3::Zero();
  install(s.view(), s.layout, s.p, m.tensile, m.cohesion);
  const Vec3 v(1e-3, 2e-3, -1e-3), w(0.2, -0.1, 0.3);
  Result ra, rs;
  for (int k = 0; k < 50; ++k) {
    a.v2 = v;
    a.p.w2 = w;
    s.v1 = v;
    s.p.w1 = w;
    ra = a.advance(1e-8);
    rs = s.advance(1e-8);
  }
  CHECK(close(ra.force2, rs.force1, 1e-9));
  CHECK(close(ra.force1, rs.force2, 1e-9));
  CHECK(close(ra.torque2, rs.torque1, 1e-9));
  CHECK(close(ra.torque1, rs.torque2, 1e-9));
  CHECK(close(ra.force1 + ra.force2, Vec3::Zero(), 1e-30));
}

TEST_CASE("a rigid rotation by a large angle changes no force", "[invariance]") {
  // positions rotated exactly, spins constant: the relative translation comes from positions
  // and the spin levers from Cayley's midpoint form, so the error falls as the square of the
  // turn per step (4x when the steps are halved) and stays small at 2 rad
  Material m = glassy();
  m.tensile = m.cohesion = 1e12;
  auto rotate = [&](const Vec3& axis, int steps, Result& ref) {
    Bond b(m, 2, 8, Vec3(1, 0.3, -0.2));
    b.v2 = Vec3(0, 1.0, 0.3);  // preload: 1e-8 m shear, 1e-6 rad bending, 2e-9 m stretch
    b.p.w2 = Vec3(50, -70, 20);
    b.p.x2 += 2e-9 * b.n();
    b.advance(1e-8);
    b.v2.setZero();
    b.p.w2.setZero();
    ref = b.peek();
    const Vec3 x2_rel = b.p.x2 - b.p.x1;
    const double angle = 2.0, dt = 1e-6, omega = angle / (steps * dt);
    for (int s = 1; s <= steps; ++s) {
      b.p.x2 = b.p.x1 + Eigen::AngleAxisd(omega * dt * s, axis) * x2_rel;  // exact positions
      b.p.w1 = b.p.w2 = omega * axis;
      b.advance(dt);
    }
    const Result r = b.peek();
    const Eigen::AngleAxisd total(angle, axis);
    return std::max((r.force2 - total * ref.force2).norm() / ref.force2.norm(),
                    (r.moment2 - total * ref.moment2).norm() / ref.moment2.norm());
  };
  for (const Vec3& axis : {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(1, 2, -0.5).normalized()}) {
    Result ref;
    const double coarse = rotate(axis, 4000, ref), fine = rotate(axis, 8000, ref);
    INFO("axis " << axis.transpose() << ": relative error " << coarse << " (4000 steps), " << fine << " (8000)");
    CHECK(fine < 1e-7);  // measured 1e-9 to 4e-9 at 8000 steps
    CHECK((fine < coarse / 3 || fine < 1e-12));
  }
}

TEST_CASE("an intact bond near the envelope keeps its shear when nothing fails", "[failure]") {
  // t between the most stressed element and the screen's conservative bound: the element loop
  // runs every step but no element fails; the shear force must still be k_s A u
  Material m = glassy();
  m.cohesion = 1e12;
  Bond b(m);
  const double theta = 1e-7;  // bending about y, then constant shear
  b.p.w2 = Vec3(0, theta / 1e-8, 0);
  b.v2 = R * b.p.w2.cross(Vec3::UnitX());
  b.advance(1e-8);
  b.p.w2.setZero();
  double max_cy = 0;
  for (int e = 0; e < b.layout.size(); ++e) max_cy = std::max(max_cy, b.layout[e].centroid.y());
  const double sigma_elem = b.bp.kn * theta * R * max_cy;        // most stressed element
  const double sigma_screen = b.bp.kn * theta * R * b.layout.max_centroid_radius();
  REQUIRE(sigma_elem < sigma_screen);
  b.view().set_strengths(0.5 * (sigma_elem + sigma_screen), b.state().cohesion());
  const double v = 1e-3, dt = 1e-8;
  b.v2 = Vec3(0, 0, v);
  Result r;
  for (int s = 0; s < 1000; ++s) r = b.advance(dt);
  CHECK(b.state().failed_tension() + b.state().failed_shear() == 0);
  CHECK(std::fabs(r.force2.z()) == Approx(b.bp.ks * area() * v * 1000 * dt).epsilon(1e-6));
}

TEST_CASE("retire: a heated bond releases the strain energy it held, about its expanded rest length",
          "[retire][thermal]") {
  const Material m = glassy();
  Bond b(m);
  const double e = 8e-6 * 500;    // alpha dT: the rest length is 2 R (1 + e)
  const double stretch = 1e-7;    // beyond it, within the strength: t / k_n = 6e6 / 3.9e13 = 1.5e-7 m
  b.p.r1 = b.p.r2 = R * (1 + e);
  b.p.e1 = b.p.e2 = e;
  b.p.x2 = Vec3(2 * R * (1 + e) + stretch, 0, 0);
  const Result held = b.advance(0);  // the bond's last update, at this distance
  REQUIRE(held.new_tension == 0);
  const double expected = 0.5 * b.bp.kn * kPi * b.bp.rb * b.bp.rb * stretch * stretch;  // (1/2) k_n A u^2
  CHECK(held.stored == Approx(expected).epsilon(1e-6));
  // retired between runs: what it releases is that energy, not the (u + 2 R e)^2 of the cold rest length
  const Result r = retire(b.view(), b.p, b.bp, b.layout, b.step + 1);
  CHECK(r.released == Approx(expected).epsilon(1e-6));
  CHECK(r.fracture_I == r.released);
  CHECK(r.new_tension == b.layout.size());
  CHECK_FALSE(b.view().bonded());
}
