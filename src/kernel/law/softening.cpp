#include "softening.h"

#include <functional>

namespace fj::law {

namespace {

// Smallest value of f over [a, b]: a scan of n intervals, then golden sections on the two intervals
// around the smallest sample (f smooth on the segment).
double smallest(const std::function<double(double)>& f, double a, double b, int n = 256) {
  double best = f(a), at = a;
  for (int k = 1; k <= n; ++k) {
    const double x = a + (b - a) * k / n, v = f(x);
    if (v < best) best = v, at = x;
  }
  const double h = (b - a) / n;
  double lo = std::max(a, at - h), hi = std::min(b, at + h);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 60 && hi - lo > 1e-14 * (std::fabs(lo) + std::fabs(hi) + 1e-300); ++it) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = f(x2);
    }
  }
  return std::min({best, f1, f2});
}

}  // namespace

double largest_length(const SofteningLaw& law, double emod, double kratio, double tan_phi, double t, double c) {
  if (!(t > 0) || !(c > 0)) return HUGE_VAL;
  // L allowed at the onset point (sigma_0, tau_0): 2 E* G_c(m) / (sigma_0^2 + K* tau_0^2)
  auto allowed = [&](double s, double tau) {
    const double en = s * s, es = kratio * tau * tau;
    const double mix = es / (en + es);
    return 2.0 * emod * mixed_mode_energy(law, mix) / (en + es);
  };
  // the Mohr-Coulomb line from pure shear (sigma 0, which is also every compressed onset) to the cut-off
  const double s_end = tan_phi > 0 ? std::min(t, c / tan_phi) : t;
  double l = smallest([&](double s) { return allowed(s, c - s * tan_phi); }, 0.0, s_end);
  // the tension cut-off from pure tension to the corner
  const double corner = c - t * tan_phi;
  if (corner > 0) l = std::min(l, smallest([&](double tau) { return allowed(t, tau); }, 0.0, corner));
  return l;
}

}  // namespace fj::law
