// Sub-models 2-4 of the flat-joint law, per element: the trial forces of an element, the
// truncated Mohr-Coulomb failure criterion, and what a failed element carries afterwards
// (nothing while open, Coulomb friction while closed). Potyondy 2012 (ARMA 12-501), element
// force-displacement law; seed D3.1 section 2 and Fig. 2. Inline: the element loop of a
// damaged bond runs them for every element every step.
#pragma once

#include <cmath>

#include "../layout.h"
#include "../pair.h"
#include "number.h"

namespace fj::law {
#include "element.inl"

// The opening field of the interface, u(rho) = dn + B.rho_u on unit-disc positions rho_u, with
// B = R_b (-theta_2, theta_1), and the step's tangential increments (centre slip, twist x R_b).
struct Deformation {
  double dn, bx, by;   // opening at the centre [m]; opening gradient on the unit disc [m]
  double dux, duy;     // slip increment of the interface centre in (t1, t2) [m]
  double dtwist;       // twist increment x R_b [m]
};

// An element's forces before the failure check.
struct ElementTrial {
  double fsx, fsy;  // shear force on body 2 in (t1, t2) [N]
  double dfx, dfy;  // its decrease in this step, k_s A (du + dtwist n x rho) [N]
  double u_c;       // mean opening (at the centroid) [m], tension positive
  double area;      // element area R_b^2 A_e [m^2]
  double fn;        // normal force k_n A u_c [N], tension positive
};

// Incremental shear force on body 2 at the element centroid, from centre slip + twist x rho
// (Potyondy 2012, element force-displacement law); normal force from the linear opening field.
inline ElementTrial element_trial(const Element& el, const BondParams& bp, double rb2, const Deformation& d,
                                  const double* fs_before) {
  ElementTrial t;
  const double ka = bp.ks * rb2 * el.area;
  t.dfx = ka * (d.dux - d.dtwist * el.centroid.y());
  t.dfy = ka * (d.duy + d.dtwist * el.centroid.x());
  t.fsx = fs_before[0] - t.dfx;
  t.fsy = fs_before[1] - t.dfy;
  t.u_c = d.dn + d.bx * el.centroid.x() + d.by * el.centroid.y();
  t.area = rb2 * el.area;
  t.fn = bp.kn * rb2 * el.area * t.u_c;
  return t;
}

enum class Failure { kNone, kTension, kShear };

// Truncated Mohr-Coulomb envelope of a bonded element (seed D3.1 Fig. 2): tension when the mean
// normal stress reaches t; else shear when |tau| reaches tau_c = c - sigma tan(phi) (tension
// positive). An unstressed element never fails (t = 0 or c = 0 mean: no strength, not broken).
inline Failure failure_mode(const ElementTrial& t, const BondParams& bp, double tensile, double cohesion) {
  const double sigma = bp.kn * t.u_c;
  if (sigma >= tensile && sigma > 0) return Failure::kTension;
  const double strength = shear_strength(sigma, cohesion, bp.tan_phi);
  const double fs2 = t.fsx * t.fsx + t.fsy * t.fsy;
  if (strength < 0 || (fs2 > 0 && fs2 >= strength * strength * t.area * t.area)) return Failure::kShear;
  return Failure::kNone;
}

// A failed element transmits normal force only while closed (u_c < 0).
inline bool closed(const ElementTrial& t) { return t.u_c < 0; }

// Scales (fx, fy) down to magnitude limit if it is larger.
inline void limit_to(double limit, double& fx, double& fy) {
  const double f2 = fx * fx + fy * fy;
  if (f2 <= limit * limit) return;
  const double scale = f2 > 0 ? limit / std::sqrt(f2) : 0.0;
  fx *= scale;
  fy *= scale;
}

// Post-failure, open joint: a failed element that is open carries nothing.
inline void open_joint(ElementTrial& t) { t.fsx = t.fsy = 0; }

// Post-failure, closed joint: Coulomb slide |F_s| <= mu |F_n|. Returns the energy the slide
// dissipates, limit x slip with slip = (|F_trial| - limit) / (k_s A).
inline double coulomb_slide(ElementTrial& t, const BondParams& bp) {
  const double limit = bp.mu * std::fabs(t.fn);
  const double trial2 = t.fsx * t.fsx + t.fsy * t.fsy;
  if (trial2 <= limit * limit) return 0.0;
  const double trial = std::sqrt(trial2);
  const double scale = trial > 0 ? limit / trial : 0.0;
  t.fsx *= scale;
  t.fsy *= scale;
  return limit * (trial - limit) / (bp.ks * t.area);
}

// The energy one step of a frictional shear force dissipates: the work of the step's mean force over its
// slip, less the change of its strain energy |F|^2 / (2 k_s A), from the force before (fb), the trial
// (fb less the step's increment) and the force after (f): (fb + f).(trial - f) / (2 k_s A) -- zero for an
// elastic step, limit x slip for a slide at a constant limit, the strain energy given up when the faces
// open. (The trapezoidal work the integrator does on the bond: softening pairs' ledger, docs.)
inline double friction_work(double fbx, double fby, double trial_x, double trial_y, double fx, double fy,
                            double ka) {
  return ((fbx + fx) * (trial_x - fx) + (fby + fy) * (trial_y - fy)) / (2.0 * ka);
}

// The element's state right after failing in mode f: a tensile failure opens it (no force);
// a shear failure keeps the normal force only in compression, with the shear force cut to
// its friction limit. Returns whether it still carries normal force.
inline bool fail(ElementTrial& t, Failure f, const BondParams& bp) {
  if (f == Failure::kTension) {
    open_joint(t);
    return false;
  }
  const bool carries = closed(t);
  limit_to(carries ? bp.mu * std::fabs(t.fn) : 0.0, t.fsx, t.fsy);
  return carries;
}

// Strain energy of one element: 1/2 k_n int u^2 dA (exact for the linear opening field on the
// element; B = R_b b acts on unit positions) plus 1/2 |F_s|^2 / (k_s A).
inline double element_energy(const Element& el, double rb, const BondParams& bp, double dn, double bx, double by,
                             double fsx, double fsy) {
  const double rb2 = rb * rb;
  const double ib = bx * (el.ixx * bx + el.ixy * by) + by * (el.ixy * bx + el.iyy * by);
  const double normal =
      0.5 * bp.kn * rb2 * (el.area * dn * dn + 2.0 * dn * (bx * el.first_moment.x() + by * el.first_moment.y()) + ib);
  return normal + 0.5 * (fsx * fsx + fsy * fsy) / (bp.ks * rb2 * el.area);
}

// Shear part alone: 1/2 |F_s|^2 / (k_s A).
inline double shear_energy(const ElementTrial& t, const BondParams& bp) {
  return 0.5 * (t.fsx * t.fsx + t.fsy * t.fsy) / (bp.ks * t.area);
}

}  // namespace fj::law
