#include "flatjoint.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fj {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Exact integrals over the annular sector r in [r1,r2], alpha in [a1,a2] (unit disc).
Element make_element(double r1, double r2, double a1, double a2) {
  Element e;
  const double da = a2 - a1;
  e.area = 0.5 * (r2 * r2 - r1 * r1) * da;
  const double m1 = (r2 * r2 * r2 - r1 * r1 * r1) / 3.0;  // int r^2 dr
  e.first_moment = Vec2(m1 * (std::sin(a2) - std::sin(a1)), m1 * (std::cos(a1) - std::cos(a2)));
  e.centroid = e.first_moment / e.area;
  const double m3 = (std::pow(r2, 4) - std::pow(r1, 4)) / 4.0;  // int r^3 dr
  const double s2 = (std::sin(2 * a2) - std::sin(2 * a1)) / 4.0;
  e.ixx = m3 * (0.5 * da + s2);
  e.iyy = m3 * (0.5 * da - s2);
  e.ixy = m3 * 0.5 * (std::pow(std::sin(a2), 2) - std::pow(std::sin(a1), 2));
  return e;
}

uint32_t mask(const double* h, int s) { return static_cast<uint32_t>(h[s]); }
void set_mask(double* h, int s, uint32_t m) { h[s] = static_cast<double>(m); }

// Rotates v by the smallest rotation that maps unit vector a onto unit vector b.
Vec3 rotate_between(const Vec3& v, const Vec3& a, const Vec3& b) {
  const Vec3 k = a.cross(b);
  const double c = a.dot(b);
  if (c <= -1.0 + 1e-12) return -v;  // half turn: undefined axis; never reached in one step
  return v * c + k.cross(v) + k * (k.dot(v) / (1.0 + c));  // Rodrigues' formula
}

struct Frame {
  Vec3 t1, t2, n;
};

Frame orthonormal(const Vec3& t1_guess, const Vec3& n) {
  Frame f;
  f.n = n;
  f.t1 = (t1_guess - t1_guess.dot(n) * n).normalized();
  f.t2 = n.cross(f.t1);
  return f;
}

// Same for a t1 already within round-off of unit length and normal to n (the turned frame):
// one Newton step of 1/sqrt(|t|^2) instead of a square root and a division.
Frame reorthonormal(const Vec3& t1_turned, const Vec3& n) {
  Frame f;
  f.n = n;
  const Vec3 t = t1_turned - t1_turned.dot(n) * n;
  f.t1 = t * (1.5 - 0.5 * t.squaredNorm());
  f.t2 = n.cross(f.t1);
  return f;
}

// The interface frame halfway through a step, from the frames at its start (t1_old, n_old)
// and its end: normalised means of the axes, second-order accurate in the turn per step. The
// means of two unit vectors a turn phi apart have length 1 - O(phi^2): one Newton step of
// 1/sqrt(|v|^2) normalises them to O(phi^4), below round-off for the turns of a stable step.
Frame mid_frame(const Vec3& t1_old, const Vec3& n_old, const Frame& end) {
  Vec3 n = 0.5 * (n_old + end.n);
  n *= 1.5 - 0.5 * n.squaredNorm();
  return reorthonormal(0.5 * (t1_old + end.t1), n);
}

// Strain energy of one element: 1/2 k_n int u^2 dA (exact for the linear opening field
// u = dn + B.rho_u on the unit element, B = R_b b) plus 1/2 |F_s|^2 / (k_s A).
double element_energy(const Element& el, double rb, const BondParams& bp, double dn, double bx,
                      double by, double fsx, double fsy) {
  const double rb2 = rb * rb;
  const double ib = bx * (el.ixx * bx + el.ixy * by) + by * (el.ixy * bx + el.iyy * by);
  const double normal = 0.5 * bp.kn * rb2 *
                        (el.area * dn * dn + 2.0 * dn * (bx * el.first_moment.x() + by * el.first_moment.y()) + ib);
  return normal + 0.5 * (fsx * fsx + fsy * fsy) / (bp.ks * rb2 * el.area);
}

// Scales (fx, fy) down to magnitude limit if it is larger.
void limit_to_friction(double limit, double& fx, double& fy) {
  const double f2 = fx * fx + fy * fy;
  if (f2 <= limit * limit) return;
  const double scale = f2 > 0 ? limit / std::sqrt(f2) : 0.0;
  fx *= scale;
  fy *= scale;
}

}  // namespace

// ------------------------------------------------------------------ Layout

std::string Layout::check(int n_rings, int n_sectors) {
  if (n_rings < 1 || n_rings > kMaxRings)
    return "fj_nr " + std::to_string(n_rings) + ": allowed 1.." + std::to_string(kMaxRings);
  if (n_sectors < 1 || n_sectors > kMaxSectors)
    return "fj_nal " + std::to_string(n_sectors) + ": allowed 1.." + std::to_string(kMaxSectors);
  if (n_rings * n_sectors > kMaxElements)
    return "fj_nr x fj_nal = " + std::to_string(n_rings * n_sectors) + ": allowed at most " +
           std::to_string(kMaxElements) + " elements";
  return "";
}

Layout::Layout(int n_rings, int n_sectors) : n_r_(n_rings), n_alpha_(n_sectors) {
  if (n_rings < 1 || n_sectors < 1) throw std::invalid_argument(check(n_rings, n_sectors));
  const double da = 2.0 * kPi / n_sectors;
  for (int k = 0; k < n_rings; ++k)
    for (int j = 0; j < n_sectors; ++j)
      elements_.push_back(make_element(double(k) / n_rings, double(k + 1) / n_rings, j * da,
                                       (j + 1) * da));
  for (const Element& e : elements_) {
    area_ += e.area;
    first_ += e.first_moment;
    ixx_ += e.ixx;
    ixy_ += e.ixy;
    iyy_ += e.iyy;
    polar_ += e.area * e.centroid.squaredNorm();
    cmax_ = std::max(cmax_, e.centroid.norm());
  }
}


// ------------------------------------------------------------------ history names

std::vector<std::string> history_names() {
  std::vector<std::string> n(slot::kSize);
  n[slot::kFlag] = "fj_flag";
  n[slot::kD0] = "fj_d0";
  for (int c = 0; c < 3; ++c) {
    n[slot::kT1 + c] = "fj_t1_" + std::to_string(c);
    n[slot::kNormal + c] = "fj_n_" + std::to_string(c);
    n[slot::kTheta + c] = "fj_theta_" + std::to_string(c);
  }
  n[slot::kMaskTension] = "fj_mask_tension";
  n[slot::kMaskShear] = "fj_mask_shear";
  n[slot::kStepFirst] = "fj_step_first";
  n[slot::kStepLast] = "fj_step_last";
  n[slot::kTensile] = "fj_tensile";
  n[slot::kCohesion] = "fj_cohesion";
  n[slot::kSlip] = "fj_slip_1";
  n[slot::kSlip + 1] = "fj_slip_2";
  n[slot::kDistPrev] = "fj_dist_prev";
  for (int e = 0; e < Layout::kMaxElements; ++e) {
    n[slot::kShear + 2 * e] = "fj_fs" + std::to_string(e) + "_1";
    n[slot::kShear + 2 * e + 1] = "fj_fs" + std::to_string(e) + "_2";
  }
  return n;
}

// ------------------------------------------------------------------ parameters

std::string check(const Material& m) {
  auto finite = [](double v) { return std::isfinite(v); };
  if (!(finite(m.emod) && m.emod > 0)) return "flatjointYoungsModulus " + fmt(m.emod) + ": must be > 0";
  if (!(finite(m.kratio) && m.kratio > 0))
    return "flatjointStiffnessRatio " + fmt(m.kratio) + ": must be > 0";
  if (!(finite(m.tensile) && m.tensile >= 0))
    return "flatjointTensileStrength " + fmt(m.tensile) + ": must be >= 0";
  if (!(finite(m.cohesion) && m.cohesion >= 0))
    return "flatjointCohesion " + fmt(m.cohesion) + ": must be >= 0";
  if (!(finite(m.friction_angle) && m.friction_angle >= 0 && m.friction_angle < 90))
    return "flatjointFrictionAngle " + fmt(m.friction_angle) + ": allowed [0, 90) degrees";
  if (!(finite(m.friction) && m.friction >= 0))
    return "flatjointFriction " + fmt(m.friction) + ": must be >= 0";
  if (!(finite(m.radius_multiplier) && m.radius_multiplier > 0))
    return "flatjointRadiusMultiplier " + fmt(m.radius_multiplier) + ": must be > 0";
  if (!(finite(m.gap) && m.gap >= 0)) return "flatjointInstallGap " + fmt(m.gap) + ": must be >= 0";
  return "";
}

BondParams make_params(const Material& m, double r1, double r2) {
  return make_params(m, std::tan(m.friction_angle * kPi / 180.0), r1, r2);
}

BondParams make_params(const Material& m, double tan_phi, double r1, double r2) {
  BondParams b;
  b.kn = m.emod / (r1 + r2);  // k_n = E*/L, L = R1 + R2 (Potyondy 2012, emod/kratio method)
  b.ks = b.kn / m.kratio;     // k_s = k_n / K*
  b.rb = m.radius_multiplier * std::min(r1, r2);  // R_b = lambda min(R1, R2)
  b.tan_phi = tan_phi;
  b.mu = m.friction;
  return b;
}

Stiffness bond_stiffness(const BondParams& bp, double lever) {
  const double a = kPi * bp.rb * bp.rb;
  const double i = kPi * std::pow(bp.rb, 4) / 4.0;  // disc second moment
  const double j = 2.0 * i;                          // disc polar moment
  return {(bp.kn + bp.ks) * a, bp.ks * a * lever * lever + std::max(bp.kn * i, bp.ks * j)};
}

// ------------------------------------------------------------------ state queries

int failed_tension(const double* h) { return __builtin_popcount(mask(h, slot::kMaskTension)); }
int failed_shear(const double* h) { return __builtin_popcount(mask(h, slot::kMaskShear)); }
int bonded_elements(const double* h, const Layout& layout) {
  return layout.size() - failed_tension(h) - failed_shear(h);
}

bool within_installation_gap(const Pair& p, double gap) {
  return (p.x2 - p.x1).norm() - p.r1 - p.r2 <= gap;
}

void install(double* h, const Layout& layout, const Pair& p, double tensile, double cohesion) {
  std::fill(h, h + history_size(layout), 0.0);
  const Vec3 d = p.x2 - p.x1;
  const double dist = d.norm();
  const Vec3 n = d / dist;
  int axis = 0;  // the global axis least aligned with n gives a well-conditioned t1
  n.cwiseAbs().minCoeff(&axis);
  const Frame f = orthonormal(Vec3::Unit(axis), n);
  h[slot::kFlag] = 1;
  h[slot::kD0] = dist;
  h[slot::kDistPrev] = dist;
  for (int c = 0; c < 3; ++c) {
    h[slot::kT1 + c] = f.t1[c];
    h[slot::kNormal + c] = n[c];
  }
  h[slot::kStepFirst] = h[slot::kStepLast] = -1;
  h[slot::kTensile] = tensile;
  h[slot::kCohesion] = cohesion;
}

// ------------------------------------------------------------------ bond law

namespace {

struct Kinematics {
  Frame f;
  double dist, c1, c2;
  double gap;    // surface gap dist - R1 - R2
  double dn;     // normal opening at the centre, total: dist - d0
  Vec3 theta;    // relative rotation in the new frame, after the increment
  Vec2 du;       // tangential relative displacement increment at the centre (t1,t2)
  double dtwist; // twist increment
  double moved = 0;   // |relative displacement of the interface centre| over the step [m]
  double turned = 0;  // |relative rotation| over the step [rad]
};

Kinematics kinematics(const double* h, const Pair& p, double dt, bool advance) {
  Kinematics k;
  const Vec3 d = p.x2 - p.x1;
  k.dist = d.norm();
  const Vec3 n = d / k.dist;
  const Vec3 n_old(h[slot::kNormal], h[slot::kNormal + 1], h[slot::kNormal + 2]);
  const Vec3 t1_old(h[slot::kT1], h[slot::kT1 + 1], h[slot::kT1 + 2]);
  Vec3 t1 = rotate_between(t1_old, n_old, n);
  if (advance) {
    // spin of the pair about the mid-step normal turns the frame (objectivity); the mean of
    // the two unit normals has unit length to O(turn angle^2), far below round-off per step
    const Vec3 n_mid = 0.5 * (n_old + n);
    const double dphi = 0.5 * (p.w1 + p.w2).dot(n_mid) * dt;
    const double p2 = dphi * dphi;  // series to phi^4: exact in double below 1e-3 rad
    const double c = std::fabs(dphi) < 1e-3 ? 1.0 - 0.5 * p2 + p2 * p2 / 24.0 : std::cos(dphi);
    const double sn = std::fabs(dphi) < 1e-3 ? dphi * (1.0 - p2 / 6.0 + p2 * p2 / 120.0) : std::sin(dphi);
    t1 = t1 * c + n.cross(t1) * sn;
  }
  k.f = reorthonormal(t1, n);
  k.c1 = 0.5 * (k.dist + p.r1 - p.r2);  // interface centre on the line of centres
  k.c2 = k.dist - k.c1;
  k.gap = k.dist - p.r1 - p.r2;
  k.dn = k.dist - h[slot::kD0];
  k.theta = Vec3(h[slot::kTheta], h[slot::kTheta + 1], h[slot::kTheta + 2]);
  k.du.setZero();
  k.dtwist = 0;
  if (advance) {
    // LIGGGHTS passes chord (half-step) velocities with end-of-step positions. A point at
    // lever r on a sphere turning by alpha = |w| dt moves by 2 tan(alpha/2) w_hat x r_mid,
    // r_mid the mean of its old and new positions (Cayley's midpoint form of a rotation):
    // so the lever uses the mean normal, unnormalised, and (2/alpha) tan(alpha/2) = 1 + alpha^2/12.
    // A rigid rotation of the pair then produces no slip, whatever the turn per step.
    const Vec3 n_avg = 0.5 * (n_old + n);
    const double f1 = 1.0 + p.w1.squaredNorm() * dt * dt / 12.0;
    const double f2 = 1.0 + p.w2.squaredNorm() * dt * dt / 12.0;
    const Vec3 d_step = d - h[slot::kDistPrev] * n_old;  // change of x2 - x1 over the step
    const Vec3 slip = d_step - dt * (k.c2 * f2 * p.w2 + k.c1 * f1 * p.w1).cross(n_avg);
    const Vec3 dw = (p.w2 - p.w1) * dt;
    // the increments belong to the whole step: take their components in the mid-step frame
    // (midpoint rule, consistent with the Cayley-midpoint spins above), not in the end frame,
    // whose first-order error feeds energy into a pair spinning about its axis (issue 14)
    k.moved = slip.norm();
    k.turned = dw.norm();
    const Frame m = mid_frame(t1_old, n_old, k.f);
    k.du = Vec2(slip.dot(m.t1), slip.dot(m.t2));
    k.dtwist = dw.dot(m.n);
    k.theta += Vec3(dw.dot(m.t1), dw.dot(m.t2), k.dtwist);
  }
  return k;
}

void record_failure(double* h, long step) {
  if (h[slot::kStepFirst] < 0) h[slot::kStepFirst] = static_cast<double>(step);
  h[slot::kStepLast] = static_cast<double>(step);
}

Result assemble(const Kinematics& k, double fn_sum, const Vec2& q_sum, const Vec2& fs_sum,
                double twist) {
  Result r;
  const Frame& f = k.f;
  const Vec3 force2 = -fn_sum * f.n + fs_sum.x() * f.t1 + fs_sum.y() * f.t2;
  r.moment2 = -q_sum.y() * f.t1 + q_sum.x() * f.t2 + twist * f.n;
  r.force2 = force2;
  r.force1 = -force2;
  r.torque2 = r.moment2 + (-k.c2 * f.n).cross(force2);
  r.torque1 = -r.moment2 + (k.c1 * f.n).cross(r.force1);
  r.normal_force = fn_sum;
  r.gap = k.gap;
  return r;
}


// ---- intact bonds in closed form: while no element has failed, every element follows the
// linear law, so the element sums reduce to the layout totals (exact, docs/cohesion_flatjoint.md), and
// a conservative bound on the most loaded element decides whether the element loop is needed.
struct Intact {
  double ux, uy;  // accumulated tangential displacement after this update, local frame [m]
  double bx, by;  // B = R_b (-theta_2, theta_1): opening gradient on the unit disc [m]
  double t;       // R_b theta_t: twist displacement at unit radius [m]
  bool safe;      // no element can reach the failure envelope in this update
};

Intact intact_state(const double* h, const Kinematics& k, const BondParams& bp, const Layout& layout) {
  Intact in;
  in.ux = h[slot::kSlip] + k.du.x();
  in.uy = h[slot::kSlip + 1] + k.du.y();
  in.bx = -k.theta.y() * bp.rb;
  in.by = k.theta.x() * bp.rb;
  in.t = k.theta.z() * bp.rb;
  const double cmax = layout.max_centroid_radius();
  const double sigma_max = bp.kn * (k.dn + std::sqrt(in.bx * in.bx + in.by * in.by) * cmax);  // >= every element's
  const double tau_max = bp.ks * (std::sqrt(in.ux * in.ux + in.uy * in.uy) + std::fabs(in.t) * cmax);
  const double ten = h[slot::kTensile], coh = h[slot::kCohesion];
  in.safe = sigma_max < ten && tau_max < coh - sigma_max * bp.tan_phi;
  return in;
}

Result intact_result(double* h, const Kinematics& k, const BondParams& bp, const Layout& layout,
                     const Intact& in, bool commit, bool with_energy) {
  const double rb = bp.rb, rb2 = rb * rb, dn = k.dn;
  const Vec2& s = layout.first_moment();
  const double a = layout.area();
  // sums of the element normal forces and moments: k_n R_b^2 (A dn + B.S), k_n R_b^3 (dn S + I B)
  const double fn = bp.kn * rb2 * (a * dn + in.bx * s.x() + in.by * s.y());
  const double qx = bp.kn * rb2 * rb * (dn * s.x() + layout.ixx() * in.bx + layout.ixy() * in.by);
  const double qy = bp.kn * rb2 * rb * (dn * s.y() + layout.ixy() * in.bx + layout.iyy() * in.by);
  // element shear forces -k_s R_b^2 a_e (U + T n x c_e), summed, and their twisting moment
  const double fsx = -bp.ks * rb2 * (a * in.ux - in.t * s.y());
  const double fsy = -bp.ks * rb2 * (a * in.uy + in.t * s.x());
  const double twist =
      -bp.ks * rb2 * rb * (s.x() * in.uy - s.y() * in.ux + in.t * layout.lumped_polar_moment());
  Result r = assemble(k, fn, Vec2(qx, qy), Vec2(fsx, fsy), twist);
  if (with_energy) {
    const double ib = in.bx * (layout.ixx() * in.bx + layout.ixy() * in.by) +
                      in.by * (layout.ixy() * in.bx + layout.iyy() * in.by);
    r.stored = 0.5 * bp.kn * rb2 * (a * dn * dn + 2 * dn * (in.bx * s.x() + in.by * s.y()) + ib) +
               0.5 * bp.ks * rb2 *
                   (a * (in.ux * in.ux + in.uy * in.uy) + 2 * in.t * (in.uy * s.x() - in.ux * s.y()) +
                    in.t * in.t * layout.lumped_polar_moment());
  }
  if (commit) {
    for (int c = 0; c < 3; ++c) {
      h[slot::kT1 + c] = k.f.t1[c];
      h[slot::kNormal + c] = k.f.n[c];
      h[slot::kTheta + c] = k.theta[c];
    }
    h[slot::kSlip] = in.ux;
    h[slot::kSlip + 1] = in.uy;
    h[slot::kDistPrev] = k.dist;
  }
  return r;
}

// Element shear forces of the stored intact state, -k_s A_e (U + R_b theta_t n x c_e), into fs.
void materialize_shear(const double* h, const BondParams& bp, const Layout& layout, double* fs) {
  const double rb2 = bp.rb * bp.rb, t = h[slot::kTheta + 2] * bp.rb;
  for (int e = 0; e < layout.size(); ++e) {
    const Element& el = layout[e];
    fs[2 * e] = -bp.ks * rb2 * el.area * (h[slot::kSlip] - t * el.centroid.y());
    fs[2 * e + 1] = -bp.ks * rb2 * el.area * (h[slot::kSlip + 1] + t * el.centroid.x());
  }
}

}  // namespace

Result update(double* h, const Pair& p, const BondParams& bp, const Layout& layout, double dt,
              bool commit, long step, bool with_energy) {
  if (layout.size() > Layout::kMaxElements)
    throw std::invalid_argument(Layout::check(layout.rings(), layout.sectors()));
  const Kinematics k = kinematics(h, p, dt, commit);
  // opening field u(rho) = dn + b.rho with b = (-theta_2, theta_1) = n.(theta x rho) per unit rho;
  // elements are stored on the unit disc: rho = R_b rho_u, so B = R_b b acts on unit positions
  const double rb = bp.rb, rb2 = rb * rb;
  const double bx = -k.theta.y() * rb, by = k.theta.x() * rb;
  const double dn = k.dn;
  const double kn_a = bp.kn * rb2, ks_a = bp.ks * rb2;  // stiffness x area scale [N/m]
  const double dux = k.du.x(), duy = k.du.y(), dtw = k.dtwist * rb;
  uint32_t mt = mask(h, slot::kMaskTension), ms = mask(h, slot::kMaskShear);
  const double ten = h[slot::kTensile], coh = h[slot::kCohesion];

  // element shear forces before this update: stored once an element has failed; derived
  // from the accumulated slip while the bond is intact (then kSlip stays the state)
  const bool intact_on_entry = (mt | ms) == 0;
  double derived[2 * Layout::kMaxElements];
  const double* fs_before = h + slot::kShear;
  Intact in{};
  if (intact_on_entry) {
    in = intact_state(h, k, bp, layout);
    if (in.safe) {
      Result r = intact_result(h, k, bp, layout, in, commit, with_energy);
      r.motion = k.moved + bp.rb * k.turned;
      return r;
    }
    materialize_shear(h, bp, layout, derived);  // an element may fail: run the element loop
    fs_before = derived;
  }

  double fn_sum = 0, qx = 0, qy = 0, fsx_sum = 0, fsy_sum = 0, twist = 0;
  double released = 0, friction = 0, stored = 0;
  int new_t = 0, new_s = 0;
  const int n = layout.size();
  for (int e = 0; e < n; ++e) {
    const Element& el = layout[e];
    const uint32_t bit = 1u << e;
    const double* fs = fs_before + 2 * e;
    // incremental shear force on body 2 at the element centroid: centre motion + twist x rho
    // (Potyondy 2012, element force-displacement law)
    const double ka = ks_a * el.area;
    double fsx = fs[0] - ka * (dux - dtw * el.centroid.y());
    double fsy = fs[1] - ka * (duy + dtw * el.centroid.x());
    const double u_c = dn + bx * el.centroid.x() + by * el.centroid.y();  // mean opening
    const double area = rb2 * el.area;
    const double fn = kn_a * el.area * u_c;  // element normal force, tension positive
    bool carries_normal = u_c < 0 || !((mt | ms) & bit);

    if (!((mt | ms) & bit)) {  // bonded: truncated Mohr-Coulomb check (seed D3.1, Fig. 2)
      const double sigma = bp.kn * u_c;  // mean normal stress of the element, tension positive
      const double strength = coh - sigma * bp.tan_phi;  // tau_c = c - sigma tan(phi), tension +
      const double fs2 = fsx * fsx + fsy * fsy;
      // an unstressed element never fails (t = 0 or c = 0 mean: no strength, not broken)
      const bool tensile = sigma >= ten && sigma > 0;
      const bool shear = !tensile && (strength < 0 || (fs2 > 0 && fs2 >= strength * strength * area * area));
      if (tensile || shear) {
        const double before = element_energy(el, rb, bp, dn, bx, by, fsx, fsy);
        if (tensile) {
          mt |= bit;
          ++new_t;
          carries_normal = false;
          fsx = fsy = 0;
        } else {
          ms |= bit;
          ++new_s;
          carries_normal = sigma < 0;
          limit_to_friction(carries_normal ? bp.mu * std::fabs(fn) : 0.0, fsx, fsy);
        }
        const double after = carries_normal ? element_energy(el, rb, bp, dn, bx, by, fsx, fsy)
                                            : 0.5 * (fsx * fsx + fsy * fsy) / (bp.ks * area);
        released += before - after;
      }
    } else if (!carries_normal) {  // failed and open: no force
      fsx = fsy = 0;
    } else {  // failed and closed: Coulomb friction |fs| <= mu |fn|
      const double limit = bp.mu * std::fabs(fn);
      const double trial2 = fsx * fsx + fsy * fsy;
      if (trial2 > limit * limit) {
        const double trial = std::sqrt(trial2);
        friction += limit * (trial - limit) / (bp.ks * area);  // limit x slip
        const double scale = trial > 0 ? limit / trial : 0.0;
        fsx *= scale;
        fsy *= scale;
      }
    }
    if (carries_normal) {
      fn_sum += fn;
      // Q = int sigma rho dA = k_n (dn S + I b), exact for the linear field (docs/cohesion_flatjoint.md)
      const double kq = bp.kn * rb2 * rb;
      qx += kq * (dn * el.first_moment.x() + el.ixx * bx + el.ixy * by);
      qy += kq * (dn * el.first_moment.y() + el.ixy * bx + el.iyy * by);
    }
    if (with_energy) {
      stored += (carries_normal ? element_energy(el, rb, bp, dn, bx, by, 0, 0) : 0.0) +
                0.5 * (fsx * fsx + fsy * fsy) / (bp.ks * area);
    }
    fsx_sum += fsx;
    fsy_sum += fsy;
    twist += rb * (el.centroid.x() * fsy - el.centroid.y() * fsx);
    if (commit) {
      h[slot::kShear + 2 * e] = fsx;
      h[slot::kShear + 2 * e + 1] = fsy;
    }
  }

  Result r = assemble(k, fn_sum, Vec2(qx, qy), Vec2(fsx_sum, fsy_sum), twist);
  r.motion = k.moved + bp.rb * k.turned;
  r.new_tension = new_t;
  r.new_shear = new_s;
  r.released = released;
  r.friction = friction;
  r.stored = stored;
  if (commit) {
    for (int c = 0; c < 3; ++c) {
      h[slot::kT1 + c] = k.f.t1[c];
      h[slot::kNormal + c] = k.f.n[c];
      h[slot::kTheta + c] = k.theta[c];
    }
    if (new_t + new_s > 0) record_failure(h, step);
    set_mask(h, slot::kMaskTension, mt);
    set_mask(h, slot::kMaskShear, ms);
    if (intact_on_entry) {  // the slip advances whether or not an element failed now
      h[slot::kSlip] = in.ux;
      h[slot::kSlip + 1] = in.uy;
    }
    h[slot::kDistPrev] = k.dist;
  }
  return r;
}

Result break_remaining(double* h, const Pair& p, const BondParams& bp, const Layout& layout,
                       long step) {
  Result before = update(h, p, bp, layout, 0.0, false, step, true);
  uint32_t mt = mask(h, slot::kMaskTension);
  const uint32_t ms = mask(h, slot::kMaskShear);
  int n = 0;
  for (int e = 0; e < layout.size(); ++e) {
    const uint32_t bit = 1u << e;
    if ((mt | ms) & bit) continue;
    mt |= bit;
    ++n;
    h[slot::kShear + 2 * e] = h[slot::kShear + 2 * e + 1] = 0;
  }
  set_mask(h, slot::kMaskTension, mt);
  if (n > 0) record_failure(h, step);
  Result after = update(h, p, bp, layout, 0.0, false, step, true);
  after.new_tension = n;
  after.released = before.stored - after.stored;
  return after;
}

Result retire(double* h, const BondParams& bp, const Layout& layout, long step) {
  // the pair as it was at the bond's last update: separation kDistPrev along the stored normal
  Pair last;
  last.x1 = Vec3::Zero();
  last.x2 = h[slot::kDistPrev] * Vec3(h[slot::kNormal], h[slot::kNormal + 1], h[slot::kNormal + 2]);
  last.w1 = last.w2 = Vec3::Zero();
  last.r1 = last.r2 = 0.5 * h[slot::kD0];  // radii enter only the levers, not the energy
  const Result held = update(h, last, bp, layout, 0.0, false, step, true);
  Result r;
  uint32_t mt = mask(h, slot::kMaskTension);
  const uint32_t ms = mask(h, slot::kMaskShear);
  for (int e = 0; e < layout.size(); ++e) {
    const uint32_t bit = 1u << e;
    if ((mt | ms) & bit) continue;
    mt |= bit;
    ++r.new_tension;
  }
  set_mask(h, slot::kMaskTension, mt);
  if (r.new_tension > 0) record_failure(h, step);
  r.released = held.stored;  // out of range, every face is open: all it held is released
  h[slot::kFlag] = 0;
  return r;
}

}  // namespace fj
