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

// Element contributions of a linear opening field u(rho) = dn + b.rho, stiffness kn:
// force = kn (A dn + b.S), moment vector Q = int sigma rho dA = kn (dn S + I b).
struct ElementGeometry {
  double area;
  Vec2 first_moment, centroid;
  double ixx, ixy, iyy;
};

ElementGeometry scaled(const Element& e, double rb) {
  const double r2 = rb * rb;
  return {e.area * r2, e.first_moment * (r2 * rb), e.centroid * rb,
          e.ixx * r2 * r2, e.ixy * r2 * r2, e.iyy * r2 * r2};
}

Vec2 second_moment_times(const ElementGeometry& g, const Vec2& b) {
  return Vec2(g.ixx * b.x() + g.ixy * b.y(), g.ixy * b.x() + g.iyy * b.y());
}

double normal_energy(const ElementGeometry& g, double kn, double dn, const Vec2& b) {
  // 1/2 kn int u^2 dA, exact for the linear field
  return 0.5 * kn * (g.area * dn * dn + 2.0 * dn * b.dot(g.first_moment) +
                     b.dot(second_moment_times(g, b)));
}

double shear_energy(double ks, double area, const Vec2& fs) {
  return 0.5 * fs.squaredNorm() / (ks * area);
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
}

double Layout::lumped_polar_moment() const {
  double s = 0;
  for (const Element& e : elements_) s += e.area * e.centroid.squaredNorm();
  return s;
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
  double dn;     // normal opening at the centre, total: dist - d0
  Vec3 theta;    // relative rotation in the new frame, after the increment
  Vec2 du;       // tangential relative displacement increment at the centre (t1,t2)
  double dtwist; // twist increment
};

Kinematics kinematics(const double* h, const Pair& p, double dt, bool advance) {
  Kinematics k;
  const Vec3 d = p.x2 - p.x1;
  k.dist = d.norm();
  const Vec3 n = d / k.dist;
  const Vec3 n_old(h[slot::kNormal], h[slot::kNormal + 1], h[slot::kNormal + 2]);
  Vec3 t1 = rotate_between(Vec3(h[slot::kT1], h[slot::kT1 + 1], h[slot::kT1 + 2]), n_old, n);
  if (advance) {
    // spin of the pair about the mid-step normal turns the frame (objectivity)
    const Vec3 n_mid = (n_old + n).normalized();
    const double dphi = 0.5 * (p.w1 + p.w2).dot(n_mid) * dt;
    t1 = t1 * std::cos(dphi) + n.cross(t1) * std::sin(dphi);
  }
  k.f = orthonormal(t1, n);
  k.c1 = 0.5 * (k.dist + p.r1 - p.r2);  // interface centre on the line of centres
  k.c2 = k.dist - k.c1;
  k.dn = k.dist - h[slot::kD0];
  k.theta = Vec3(h[slot::kTheta], h[slot::kTheta + 1], h[slot::kTheta + 2]);
  k.du.setZero();
  k.dtwist = 0;
  if (advance) {
    const Vec3 vrel = (p.v2 - p.v1) - (k.c2 * p.w2 + k.c1 * p.w1).cross(n);
    const Vec3 dw = (p.w2 - p.w1) * dt;
    k.du = Vec2(vrel.dot(k.f.t1), vrel.dot(k.f.t2)) * dt;
    k.dtwist = dw.dot(n);
    k.theta += Vec3(dw.dot(k.f.t1), dw.dot(k.f.t2), k.dtwist);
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
  return r;
}

}  // namespace

Result update(double* h, const Pair& p, const BondParams& bp, const Layout& layout, double dt,
              bool commit, long step) {
  if (layout.size() > Layout::kMaxElements) throw std::invalid_argument(Layout::check(layout.rings(), layout.sectors()));
  const Kinematics k = kinematics(h, p, dt, commit);
  // opening field u(rho) = dn + b.rho, b = (-theta_2, theta_1): n.(theta x rho)
  const Vec2 b(-k.theta.y(), k.theta.x());
  uint32_t mt = mask(h, slot::kMaskTension), ms = mask(h, slot::kMaskShear);
  const double ten = h[slot::kTensile], coh = h[slot::kCohesion];

  double fn_sum = 0, twist = 0, released = 0, friction = 0, stored = 0;
  Vec2 q_sum = Vec2::Zero(), fs_sum = Vec2::Zero();
  int new_t = 0, new_s = 0;
  for (int e = 0; e < layout.size(); ++e) {
    const ElementGeometry g = scaled(layout[e], bp.rb);
    const uint32_t bit = 1u << e;
    const bool bonded = !((mt | ms) & bit);
    double* fs_slot = h + slot::kShear + 2 * e;
    Vec2 fs(fs_slot[0], fs_slot[1]);
    // shear displacement increment at the element centroid: centre + twist x rho
    const Vec2 dus = k.du + k.dtwist * Vec2(-g.centroid.y(), g.centroid.x());
    fs -= bp.ks * g.area * dus;  // incremental shear force on body 2 (Potyondy 2012)

    const double u_c = k.dn + b.dot(g.centroid);  // mean opening of the element
    double fn = bp.kn * g.area * u_c;              // element normal force, tension positive
    Vec2 q = bp.kn * (k.dn * g.first_moment + second_moment_times(g, b));
    bool carries_normal = bonded || u_c < 0;

    if (bonded) {
      const double sigma = fn / g.area, tau = fs.norm() / g.area;
      const double before = normal_energy(g, bp.kn, k.dn, b) + shear_energy(bp.ks, g.area, fs);
      if (sigma >= ten) {  // tensile failure (seed Fig. 2, tension cut-off)
        mt |= bit;
        ++new_t;
        carries_normal = false;
        fs.setZero();
      } else if (tau >= coh - sigma * bp.tan_phi) {  // shear: tau >= c - sigma tan(phi), Fig. 2
        ms |= bit;
        ++new_s;
        carries_normal = sigma < 0;
        const double limit = carries_normal ? bp.mu * std::fabs(fn) : 0.0;
        if (fs.norm() > limit) fs *= limit / fs.norm();
      }
      if ((mt | ms) & bit) {  // failed in this update: the energy it held is released
        const double after =
            (carries_normal ? normal_energy(g, bp.kn, k.dn, b) : 0.0) + shear_energy(bp.ks, g.area, fs);
        released += before - after;
      }
    } else if (!carries_normal) {  // failed and open: no force
      fs.setZero();
    } else {  // failed and closed: Coulomb friction |fs| <= mu |fn|
      const double limit = bp.mu * std::fabs(fn);
      const double trial = fs.norm();
      if (trial > limit) {
        friction += limit * (trial - limit) / (bp.ks * g.area);  // limit x slip
        fs *= (trial > 0 ? limit / trial : 0.0);
      }
    }
    if (!carries_normal) {
      fn = 0;
      q.setZero();
    } else {
      stored += normal_energy(g, bp.kn, k.dn, b);
    }
    stored += shear_energy(bp.ks, g.area, fs);
    fn_sum += fn;
    q_sum += q;
    fs_sum += fs;
    twist += g.centroid.x() * fs.y() - g.centroid.y() * fs.x();
    if (commit) {
      fs_slot[0] = fs.x();
      fs_slot[1] = fs.y();
    }
  }

  Result r = assemble(k, fn_sum, q_sum, fs_sum, twist);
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
  }
  return r;
}

Result break_remaining(double* h, const Pair& p, const BondParams& bp, const Layout& layout,
                       long step) {
  Result before = update(h, p, bp, layout, 0.0, false, step);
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
  Result after = update(h, p, bp, layout, 0.0, false, step);
  after.new_tension = n;
  after.released = before.stored - after.stored;
  return after;
}

}  // namespace fj
