// Sub-model 4b of the flat-joint law: softening of an element along a traction-separation law
// written in opening, with a fracture energy (docs/cohesion_flatjoint.md, "Softening"). Plain
// C++, scalar: it runs in the element loop of damaged bonds only.
//
// An element of area A that reaches the truncated Mohr-Coulomb envelope softens with a scalar
// damage D (0 intact, 1 separated) instead of failing at once. Its undamaged part (1 - D) A is
// elastic in tension, compression and shear; its damaged part D A carries contact in compression
// and Coulomb friction (Alfano and Sacco 2006, Int. J. Numer. Meth. Eng. 68):
//   sigma = (1 - D) k_n u (u > 0),  k_n u (u <= 0);   tau = (1 - D) k_s s + D tau_d, |tau_d| <= mu |sigma|.
// D follows the largest effective opening of the undamaged part,
//   delta = sqrt(<u>^2 + (k_s / k_n) s^2)                 (Camanho and Davila 2002, NASA/TM-2002-211737,
// with the shear weighted by the stiffness ratio, so that k_n delta^2 / 2 is the part's strain energy per area),
// along the ray of the current (u, s): the onset delta_0 is where that ray meets the envelope, and the
// ray dissipates the fracture energy G_c of its mode mix m = G_II / (G_I + G_II) (its shear share of
// the strain energy), by Benzeggagh and Kenane (1996, Compos. Sci. Technol. 56):
//   G_c = G_I + (G_II - G_I) m^eta.
// Under compression the envelope's shear strength is c - sigma tan(phi) and the softening is that of pure
// shear scaled with it, G_c = G_II (tau_0 / c)^2 (the mode II toughness of rock rising linearly with the
// confinement: Rao et al. 2003, Int. J. Rock Mech. Min. Sci. 40). D never decreases.
#pragma once

#include <algorithm>
#include <cfloat>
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

// Fracture energy at the mode mix m = G_II / (G_I + G_II) [J/m^2] (Benzeggagh and Kenane 1996).
inline double mixed_mode_energy(const SofteningLaw& law, double m) {
  return law.g1 + (law.g2 - law.g1) * (law.eta == 1 ? m : std::pow(m, law.eta));
}

// The exponential law is cut where its traction has fallen to this fraction of the peak; its decay
// length makes the area up to the cut G_c exactly, so the element dissipates G_c A in all.
constexpr double kExponentialResidual = 1e-3;

// The ray of an element's undamaged part: where it is, where it started to soften, what it dissipates.
// With delta the effective opening now and delta_0 at the ray's onset: load = delta / delta_0, and the
// part's strain energy per area k_n delta^2 / 2 = e2 / 2, so k_n delta_0^2 = e2 / load^2.
struct Ray {
  double load = 0;      // delta / delta_0: the stress point as a multiple of its onset on the envelope
  double e2 = 0;        // k_n delta^2 = sigma^2 / k_n (open) + tau^2 / k_s [J/m^2]
  double es = 0;        // its shear part tau^2 / k_s [J/m^2]
  double strength = 0;  // compressed: the Mohr-Coulomb strength over c, 1 - sigma tan(phi) / c; 0 on the tension side
  bool tension = true;  // the ray meets the envelope on the tension cut-off (else the Mohr-Coulomb line)
  bool stressed() const { return load > 0; }
  double delta(double kn) const { return std::sqrt(e2 / kn); }                     // [m]
  double delta0(double kn) const { return stressed() ? delta(kn) / load : HUGE_VAL; }  // [m]
  // shear share of the ray's energy, G_II / (G_I + G_II) [-] (1 compressed)
  double mix() const { return strength > 0 ? 1.0 : (e2 > 0 ? es / e2 : 0.0); }
  double mix(double inv_e2) const { return strength > 0 ? 1.0 : es * inv_e2; }  // the same, given 1 / e2
  // fracture energy of this ray [J/m^2]: Benzeggagh-Kenane 1996; compressed, that of pure shear
  // scaled with the strength
  double gc(const SofteningLaw& law) const { return gc_at_mix(law, mix()); }
  double gc_at_mix(const SofteningLaw& law, double m) const {
    return strength > 0 ? law.g2 * strength * strength : mixed_mode_energy(law, m);
  }
  // gc e2, without a division where eta = 1 [J^2/m^4]
  double gc_e2(const SofteningLaw& law) const {
    if (strength == 0 && law.eta == 1) return law.g1 * e2 + (law.g2 - law.g1) * es;
    return gc(law) * e2;
  }
};

// The reciprocals the rays of one bond share.
struct RayScales {
  double inv_kn = 0, inv_ks = 0, inv_t = 0, inv_c = 0, tan_phi = 0, inv_rb2 = 0;
  RayScales() = default;  // (a bond without softening elements needs none)
  RayScales(double kn, double ks, double t, double c, double tp, double rb = 1)
      : inv_kn(1 / kn), inv_ks(1 / ks), inv_t(1 / t), inv_c(1 / c), tan_phi(tp), inv_rb2(1 / (rb * rb)) {}
};

// sigma = k_n u, tau = k_s |s|: the undamaged part's stresses [Pa]; the strengths t, c > 0.
inline Ray ray_of(double sigma, double tau, const RayScales& k) {
  Ray r;
  const double en = sigma > 0 ? sigma * sigma * k.inv_kn : 0.0;  // 2 x normal strain energy per area
  r.es = tau * tau * k.inv_ks;                                      // 2 x shear strain energy per area
  r.e2 = en + r.es;
  if (sigma >= 0) {
    const double lt = sigma * k.inv_t, ls = (tau + sigma * k.tan_phi) * k.inv_c;  // cut-off, Mohr-Coulomb (seed D3.1 Fig. 2)
    r.load = std::max(lt, ls);
    r.tension = lt >= ls;
  } else {
    r.strength = 1 - sigma * k.tan_phi * k.inv_c;  // the Mohr-Coulomb line at this compression, over c
    r.load = tau * k.inv_c / r.strength;
    r.tension = false;
  }
  return r;
}
inline Ray ray_of(double sigma, double tau, double kn, double ks, double t, double c, double tan_phi) {
  return ray_of(sigma, tau, RayScales(kn, ks, t, c, tan_phi));
}

// The law along a ray in the ratio lambda = kappa / delta_0 of the largest effective opening kappa to the
// onset's, with r = 2 G_c / (k_n delta_0^2), the law's reserve: G_c over the strain energy per area at the
// onset. The effective traction is T = (1 - D) k_n kappa. Linear: T falls from k_n delta_0 to 0 at
// lambda = r (delta_f = 2 G_c / (k_n delta_0)), D = r (lambda - 1) / (lambda (r - 1)). Exponential:
// T = k_n delta_0 exp(-a (lambda - 1)), a = delta_0 / delta_s = 2 (1 - rho) / (r - 1) so that the work up to
// the cut at T = rho k_n delta_0 (rho = kExponentialResidual) is G_c: D = 1 - exp(-a (lambda - 1)) / lambda.
class Softening {
public:
  Softening(const Ray& ray, const SofteningLaw& law) : shape_(law.shape) {
    const double inv_e2 = ray.e2 > 0 ? 1 / ray.e2 : 0.0;  // (0: an unstressed ray, r = 0, which no caller uses)
    mix_ = ray.mix(inv_e2);
    gc_ = ray.gc_at_mix(law, mix_);
    r_ = 2 * gc_ * ray.load * ray.load * inv_e2;  // 2 G_c / (k_n delta_0^2)
    if (shape_ == Shape::kLinear) {
      end_ = r_;
    } else {
      a_ = 2 * (1 - kExponentialResidual) / (r_ - 1);
      end_ = 1 + std::log(1 / kExponentialResidual) / a_;  // the cut
    }
  }
  // Whether the law is a function of the opening (no snap-back): G_c > k_n delta_0^2 / 2.
  bool stable() const { return r_ > 1; }
  double mix() const { return mix_; }  // the ray's shear share, G_II / (G_I + G_II) [-]
  // Whether the ray's damage may exceed d, decided without a division for the linear law with eta = 1 or a
  // compressed ray (a stable law's damage(load) > d is load (r - d (r - 1)) > r; times e2^2, with
  // r e2^2 = Q = 2 load^2 G_c e2); true for the others (and for a law that would snap back, r <= 1, which
  // the caller reports). Round-off can only turn a growth of an ulp into none.
  static bool may_grow(const Ray& ray, const SofteningLaw& law, double d) {
    if (law.shape != Shape::kLinear || (law.eta != 1 && ray.strength == 0) || !(ray.load > 1)) return ray.load > 1;
    const double e2sq = ray.e2 * ray.e2;
    const double q = 2 * ray.load * ray.load * ray.gc_e2(law);
    return !(q > e2sq) || ray.load * (q - d * (q - e2sq)) > q;
  }

  // Damage at the largest opening lambda = kappa / delta_0 (1 from the separation on).
  double damage(double lambda) const {
    if (!(lambda > 1)) return 0.0;
    if (lambda >= end_) return 1.0;
    if (shape_ == Shape::kLinear) return r_ * (lambda - 1) / (lambda * (r_ - 1));
    return 1.0 - std::exp(-a_ * (lambda - 1)) / lambda;
  }
  // Energy per area dissipated on this ray up to damage D [J/m^2] (G_c at separation): the work along the
  // law to lambda(D) less the strain energy (1 - D) k_n kappa^2 / 2 still held.
  double dissipated(double d) const {
    if (!(d > 0)) return 0.0;
    if (d >= 1) return gc_;
    if (shape_ == Shape::kLinear) return gc_ * d / (r_ - d * (r_ - 1));  // = k_n delta_0 kappa D / 2: work - held
    const double y = opening(d), scale = 2 * gc_ / r_;  // k_n delta_0^2
    const double work = 0.5 * scale * (1 + 2 * (1 - std::exp(-a_ * (y - 1))) / a_);
    return work - 0.5 * (1 - d) * scale * y * y;
  }
  // The same from damage d0 to d1 >= d0 [J/m^2]; linear: the difference of G_c d / (r - d (r - 1)) over
  // one division.
  double dissipated_between(double d0, double d1) const {
    if (shape_ != Shape::kLinear) return dissipated(d1) - dissipated(d0);
    return gc_ * r_ * (d1 - d0) / ((r_ - d0 * (r_ - 1)) * (r_ - d1 * (r_ - 1)));
  }
  // lambda = kappa / delta_0 at damage D in [0, 1).
  double opening(double d) const {
    if (shape_ == Shape::kLinear) return r_ / (r_ - d * (r_ - 1));
    // (1 - D) y = exp(-a (y - 1)): f(y) = ln y + a (y - 1) + ln(1 - D) = 0, f increasing and concave:
    // Newton from y = 1 (f <= 0) rises monotonically to the root, quadratically near it; it stops where
    // the step is round-off (a few ulps, which f's own rounding keeps making)
    const double l = std::log1p(-d);
    double y = 1.0;
    for (int it = 0; it < 100; ++it) {
      const double step = -(std::log(y) + a_ * (y - 1.0) + l) / (1.0 / y + a_);
      y += step;
      if (!(step > 4 * DBL_EPSILON * y)) break;
    }
    return y;
  }

private:
  Shape shape_;
  double mix_ = 0, gc_ = 0, r_ = 0, a_ = 0, end_ = 0;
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
  double own_bending_now = 0; // the same at the end of the step [J]
};

// t: the element's trial, its shear force that of the undamaged part f_u; fd_before: the damaged part's
// shear force before the step (d_old > 0). bp.soft: the law (nullptr: the damage stays as it is).
// before(): the PartBefore of the step, asked for only when the damage grows. Its own bending, the
// element's normal strain energy beyond that of its mean opening, k_n int (u - u_c)^2 dA / 2 (which the law
// of the mean opening does not see) [J], is lost with the area damaged, whose closed faces touch at the
// element's centroid only (flatjoint.cpp).
// The damage is that of the ray now; the energy dissipated from D_old to D_new is taken on the ray of the
// step's midpoint (the mean of the stresses before and after): exact when the ray does not turn (a pull
// along one ray telescopes to G_c A), second order in the step when it does.
// scales: the bond's RayScales (its stiffnesses and strengths, t, c > 0); inv_area = 1 / t.area.
template <class Before>
inline SoftStep soften(const ElementTrial& t, double inv_area, double d_old, const double* fd_before,
                       const BondParams& bp, const RayScales& scales, Before before_step) {
  SoftStep r;
  // the damaged part slides as a failed element does, on the element's own contact (Alfano and Sacco
  // 2006); it starts from the undamaged part's state (no slip of its own yet)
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
  if (d_old > 0 && (fd_before[0] != 0 || fd_before[1] != 0 || dp.fsx != 0 || dp.fsy != 0))  // (open: no work)
    r.friction = d_old * friction_work(fd_before[0], fd_before[1], trial_x, trial_y, dp.fsx, dp.fsy, bp.ks * t.area);
  r.fdx = dp.fsx;
  r.fdy = dp.fsy;
  r.damage = d_old;
  if (bp.soft) {
    const SofteningLaw law = softening_law(*bp.soft);
    const double tau = std::sqrt(t.fsx * t.fsx + t.fsy * t.fsy) * inv_area;
    const Ray ray = ray_of(bp.kn * t.u_c, tau, scales);
    r.tension = ray.tension && t.u_c > 0;
    if (ray.stressed() && Softening::may_grow(ray, law, d_old)) {  // (else on the damaged secant: nothing grows)
      const Softening s(ray, law);
      r.snap_back = !s.stable();
      const double d_new = s.damage(ray.load);
      if (d_new > d_old && !r.snap_back) {
        // the energy the law dissipates from D_old to D_new on the midpoint's ray, less what the damaged part
        // now holds in the area it gained (the damage's driving energy is psi_undamaged - psi_damaged:
        // Alfano and Sacco 2006), and with the own bending the area takes along
        const PartBefore before = before_step();
        const Ray mid = ray_of(0.5 * (before.sigma + bp.kn * t.u_c), 0.5 * (before.tau + tau), scales);
        Softening sm = s;
        if (mid.stressed()) {
          const Softening m(mid, law);
          if (m.stable()) sm = m;
        }
        const double held = 0.5 * (dp.fsx * dp.fsx + dp.fsy * dp.fsy) * scales.inv_ks * inv_area;
        const double gained = std::min(d_new, 1.0) - d_old;
        const double e = t.area * sm.dissipated_between(d_old, std::min(d_new, 1.0)) - gained * held;
        const double bending = gained * 0.5 * (before.own_bending_now + before.own_bending);
        const double mix = s.mix();
        r.fracture_I = (1 - mix) * e + bending;
        r.fracture_II = mix * e;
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
