// Sub-model 4b of the flat-joint law: softening of an element along a traction-separation law
// written in opening, with a fracture energy (docs/cohesion_flatjoint.md, "Softening"). Plain
// C++, scalar: it runs in the element loop of damaged bonds only.
//
// An element of area A that reaches the truncated Mohr-Coulomb envelope softens with a scalar
// damage D (0 intact, 1 separated) instead of failing at once. Its undamaged part (1 - D) A is
// elastic in tension, compression and shear; its damaged part D A carries contact in compression
// and Coulomb friction (Alfano and Sacco 2006, Int. J. Numer. Meth. Eng. 68, eq. 9-12):
//   sigma = (1 - D) k_n u (u > 0),  k_n u (u <= 0);   tau = (1 - D) k_s s + D tau_d, |tau_d| <= mu |sigma|.
// D follows the largest effective opening of the undamaged part,
//   delta = sqrt(<u>^2 + (k_s / k_n) s^2)                 (Camanho and Davila 2002, NASA/TM-2002-211737, eq. 12,
// with the shear weighted by the stiffness ratio, so that k_n delta^2 / 2 is the part's strain energy per area),
// along the ray of the current (u, s): the onset delta_0 is where that ray meets the envelope, and the
// ray dissipates the fracture energy G_c of its mode mix m = G_II / (G_I + G_II) (its shear share of
// the strain energy), by Benzeggagh and Kenane (1996, Compos. Sci. Technol. 56, eq. 5):
//   G_c = G_I + (G_II - G_I) m^eta.
// Under compression the envelope's shear strength is c - sigma tan(phi) and the softening is that of pure
// shear scaled with it, G_c = G_II (tau_0 / c)^2 (the mode II toughness of rock rising linearly with the
// confinement: Rao et al. 2003, Int. J. Rock Mech. Min. Sci. 40, Fig. 9). D never decreases.
#pragma once

#include <algorithm>
#include <cmath>

#include "../properties.h"
#include "element.h"

namespace fj::law {

enum class Shape : int { kLinear = 1, kExponential = 2 };

struct SofteningLaw {
  double g1 = 0;   // G_I, mode I fracture energy [J/m^2]
  double g2 = 0;   // G_II, mode II fracture energy (shear at zero normal stress) [J/m^2]
  double eta = 1;  // Benzeggagh-Kenane exponent [-]
  Shape shape = Shape::kLinear;
};

// The exponential law is cut where its traction has fallen to this fraction of the peak; its decay
// length makes the area up to the cut G_c exactly, so the element dissipates G_c A in all.
constexpr double kExponentialResidual = 1e-3;

// The ray of an element's undamaged part: where it is, where it started to soften, what it dissipates.
struct Ray {
  double delta = 0;   // effective opening now [m]
  double delta0 = 0;  // effective opening at the onset on this ray [m] (+inf: unstressed)
  double gc = 0;      // fracture energy of this ray [J/m^2]
  double mix = 0;     // shear share of the ray's energy, G_II / (G_I + G_II) [-]
  bool tension = true;  // the ray meets the envelope on the tension cut-off (else the Mohr-Coulomb line)
};

// sigma = k_n u, tau = k_s |s|: the undamaged part's stresses [Pa]; t, c > 0 the element's strengths.
inline Ray ray_of(double sigma, double tau, double kn, double ks, double t, double c, double tan_phi,
                  const SofteningLaw& law) {
  Ray r;
  const double en = sigma > 0 ? sigma * sigma / kn : 0.0;  // 2 x normal strain energy per area
  const double es = tau * tau / ks;                          // 2 x shear strain energy per area
  r.delta = std::sqrt((en + es) / kn);
  double load;  // the ray's stress point as a multiple of its onset point on the envelope
  if (sigma >= 0) {
    const double lt = sigma / t, ls = (tau + sigma * tan_phi) / c;  // cut-off, Mohr-Coulomb (seed D3.1 Fig. 2)
    load = std::max(lt, ls);
    r.tension = lt >= ls;
    r.mix = en + es > 0 ? es / (en + es) : 0.0;
    r.gc = law.g1 + (law.g2 - law.g1) * std::pow(r.mix, law.eta);  // Benzeggagh-Kenane 1996 eq. 5
  } else {
    const double strength = c - sigma * tan_phi;  // the Mohr-Coulomb line at this compression
    load = tau / strength;
    r.tension = false;
    r.mix = 1;
    r.gc = law.g2 * (strength / c) * (strength / c);
  }
  r.delta0 = load > 0 ? r.delta / load : HUGE_VAL;
  return r;
}

// The law along a ray: traction-free at separation, the effective traction T(kappa) = (1 - D) k_n kappa
// on the softening branch. Linear: T falls from k_n delta_0 to 0 at delta_f = 2 G_c / (k_n delta_0).
// Exponential: T = k_n delta_0 exp(-(kappa - delta_0) / delta_s), cut at kExponentialResidual.
class Softening {
public:
  Softening(const Ray& r, double kn, Shape shape) : d0_(r.delta0), kn_(kn), gc_(r.gc), shape_(shape) {
    if (shape_ == Shape::kLinear) {
      df_ = 2.0 * gc_ / (kn_ * d0_);
    } else {
      ds_ = (gc_ - 0.5 * kn_ * d0_ * d0_) / (kn_ * d0_ * (1.0 - kExponentialResidual));
      df_ = d0_ + std::log(1.0 / kExponentialResidual) * ds_;  // the cut
    }
  }
  // Whether the law is a function of the opening (no snap-back): G_c > k_n delta_0^2 / 2.
  bool stable() const { return df_ > d0_; }
  double onset() const { return d0_; }
  double separation() const { return df_; }  // end of the law (linear) or its cut (exponential) [m]

  // Damage at the largest effective opening kappa (1 from the separation on).
  double damage(double kappa) const {
    if (!(kappa > d0_)) return 0.0;
    if (kappa >= df_) return 1.0;
    if (shape_ == Shape::kLinear) return df_ * (kappa - d0_) / (kappa * (df_ - d0_));
    return 1.0 - d0_ * std::exp(-(kappa - d0_) / ds_) / kappa;
  }
  // Energy per area dissipated on this ray up to damage D < 1 [J/m^2] (G_c at separation): the
  // work along the law to kappa(D) less the strain energy (1 - D) k_n kappa^2 / 2 still held.
  double dissipated(double d) const {
    if (!(d > 0)) return 0.0;
    if (d >= 1) return gc_;
    const double kappa = opening(d);
    if (shape_ == Shape::kLinear) return 0.5 * kn_ * d0_ * kappa * d;  // = work - held, in closed form
    const double x = (kappa - d0_) / ds_;
    const double work = 0.5 * kn_ * d0_ * d0_ + kn_ * d0_ * ds_ * (1.0 - std::exp(-x));
    return work - 0.5 * (1.0 - d) * kn_ * kappa * kappa;
  }
  // The largest effective opening kappa of damage D in [0, 1) on this ray [m].
  double opening(double d) const {
    if (shape_ == Shape::kLinear) return d0_ * df_ / (df_ - d * (df_ - d0_));
    // (1 - D) kappa = delta_0 exp(-(kappa - delta_0) / delta_s) for y = kappa / delta_0, a = delta_0 / delta_s:
    // f(y) = ln y + a (y - 1) + ln(1 - D) = 0, f increasing and concave: Newton from y = 1 (f <= 0) rises
    // monotonically to the root, quadratically near it
    const double a = d0_ / ds_, l = std::log1p(-d);
    double y = 1.0;
    for (int it = 0; it < 100; ++it) {
      const double step = -(std::log(y) + a * (y - 1.0) + l) / (1.0 / y + a);
      y += step;
      if (!(std::fabs(step) > 1e-16 * y)) break;
    }
    return d0_ * y;
  }

private:
  double d0_, kn_, gc_;
  Shape shape_;
  double df_ = 0, ds_ = 0;
};

inline SofteningLaw softening_law(const Material& m) {
  return {m.fracture_energy, m.shear_fracture_energy, m.mode_mix_exponent,
          m.softening == 2 ? Shape::kExponential : Shape::kLinear};
}

// One step of an element that softens (d_old > 0) or reaches the envelope now (d_old = 0).
struct SoftStep {
  double damage = 0;      // D after the step (1: separated)
  bool tension = true;    // the ray meets the envelope on the tension cut-off: a separation is a tensile failure
  bool snap_back = false; // the law of this ray snaps back (the deck's set-up refuses such elements)
  double fsx = 0, fsy = 0;  // the element's shear force, (1 - D) f_u + D f_d (separated: f_d) [N]
  double fdx = 0, fdy = 0;  // the damaged part's shear force f_d after the step [N]
  double fracture_I = 0, fracture_II = 0;  // dissipated by damage in the step, opening and sliding shares [J]
  double friction = 0;    // dissipated by the damaged part's Coulomb slide [J]
};

// The undamaged part at the start of the step (for the dissipation's midpoint rule).
struct PartBefore {
  double sigma = 0, tau = 0;  // its stresses k_n u_c, |f_u| / A [Pa]
  double own_bending = 0;     // the element's normal strain energy beyond that of its mean opening [J]
};

// t: the element's trial, its shear force that of the undamaged part f_u; fd_before: the damaged part's
// shear force before the step (d_old > 0). bp.soft: the law (nullptr: the damage stays as it is).
// own_bending: the element's normal strain energy beyond that of its mean opening now, k_n int (u - u_c)^2 dA / 2
// (its own bending, which the law of the mean opening does not see) [J]: lost with the area damaged, whose
// closed faces touch at the element's centroid only (flatjoint.cpp).
// The damage is that of the ray now; the energy dissipated from D_old to D_new is taken on the ray of the
// step's midpoint (the mean of the stresses before and after): exact when the ray does not turn (a pull
// along one ray telescopes to G_c A), second order in the step when it does.
inline SoftStep soften(const ElementTrial& t, double d_old, const double* fd_before, const BondParams& bp,
                       double tensile, double cohesion, double own_bending, const PartBefore& before) {
  SoftStep r;
  // the damaged part slides as a failed element does, on the element's own contact (Alfano and Sacco 2006
  // eq. 11); it starts from the undamaged part's state (no slip of its own yet)
  ElementTrial dp = t;
  if (d_old > 0) {
    dp.fsx = fd_before[0] - t.dfx;
    dp.fsy = fd_before[1] - t.dfy;
  }
  const double trial_x = dp.fsx, trial_y = dp.fsy;
  if (closed(dp)) {
    coulomb_slide(dp, bp);
  } else {
    open_joint(dp);
  }
  if (d_old > 0) r.friction = d_old * friction_work(fd_before[0], fd_before[1], trial_x, trial_y, dp.fsx, dp.fsy,
                                                    bp.ks * t.area);
  r.fdx = dp.fsx;
  r.fdy = dp.fsy;
  r.damage = d_old;
  if (bp.soft) {
    const SofteningLaw law = softening_law(*bp.soft);
    const double tau = std::sqrt(t.fsx * t.fsx + t.fsy * t.fsy) / t.area;
    const Ray ray = ray_of(bp.kn * t.u_c, tau, bp.kn, bp.ks, tensile, cohesion, bp.tan_phi, law);
    r.tension = ray.tension && t.u_c > 0;
    if (ray.delta > 0 && ray.delta0 < HUGE_VAL) {
      const Softening s(ray, bp.kn, law.shape);
      r.snap_back = !s.stable();
      const double d_new = s.damage(ray.delta);
      if (d_new > d_old && !r.snap_back) {
        // the energy the law dissipates from D_old to D_new on the midpoint's ray, less what the damaged part
        // now holds in the area it gained (the damage's driving energy is psi_undamaged - psi_damaged:
        // Alfano and Sacco eq. 15), and with the own bending the area takes along while open
        const Ray mid = ray_of(0.5 * (before.sigma + bp.kn * t.u_c), 0.5 * (before.tau + tau), bp.kn, bp.ks, tensile,
                               cohesion, bp.tan_phi, law);
        const Softening sm = mid.delta > 0 && mid.delta0 < HUGE_VAL && Softening(mid, bp.kn, law.shape).stable()
                                 ? Softening(mid, bp.kn, law.shape) : s;
        const double held = 0.5 * (dp.fsx * dp.fsx + dp.fsy * dp.fsy) / (bp.ks * t.area);
        const double gained = std::min(d_new, 1.0) - d_old;
        const double e = t.area * (sm.dissipated(d_new) - sm.dissipated(d_old)) - gained * held;
        const double bending = gained * 0.5 * (own_bending + before.own_bending);
        r.fracture_I = (1 - ray.mix) * e + bending;
        r.fracture_II = ray.mix * e;
        r.damage = std::min(d_new, 1.0);
      }
    }
  }
  const double d = r.damage;
  if (d >= 1) {  // separated: a failed element from now on
    r.fsx = r.fdx;
    r.fsy = r.fdy;
  } else {
    r.fsx = (1 - d) * t.fsx + d * r.fdx;
    r.fsy = (1 - d) * t.fsy + d * r.fdy;
  }
  return r;
}

// The largest centre distance L = R1 + R2 at which an element of these properties softens without
// snap-back on every ray: L < 2 E* G_c / (sigma_0^2 + K* tau_0^2) at every onset point (sigma_0, tau_0)
// of the tension side of the envelope (k_n = E*/L, k_s = k_n / K*); compression asks what pure shear
// asks, L < 2 E* G_II / (K* c^2). [m]; +inf when the element has no strength to soften (t or c = 0).
double largest_length(const SofteningLaw& law, double emod, double kratio, double tan_phi, double t, double c);

}  // namespace fj::law
