#include "bounds.h"

#include <algorithm>
#include <stdexcept>

namespace fj::post {
namespace {

// HS bulk modulus with reference phase a (fraction fa) and other phase b (docs/formulas.md, K-).
double hs_bulk(double Ka, double Ga, double fa, double Kb, double fb) {
  if (Kb == Ka || fb == 0) return Ka;
  if (3 * Ka + 4 * Ga == 0) return fa == 0 ? Kb : 0;  // void reference: a connected void carries nothing
  return Ka + fb / (1 / (Kb - Ka) + 3 * fa / (3 * Ka + 4 * Ga));
}

// HS shear modulus with reference phase a (docs/formulas.md, G-).
double hs_shear(double Ka, double Ga, double fa, double Gb, double fb) {
  if (Gb == Ga || fb == 0) return Ga;
  if (Ga == 0) return fa == 0 ? Gb : 0;
  return Ga + fb / (1 / (Gb - Ga) + 6 * fa * (Ka + 2 * Ga) / (5 * Ga * (3 * Ka + 4 * Ga)));
}

double reuss(double a, double fa, double b, double fb) {
  if ((a == 0 && fa > 0) || (b == 0 && fb > 0)) return 0;
  return 1 / ((fa > 0 ? fa / a : 0) + (fb > 0 ? fb / b : 0));
}

}  // namespace

Moduli from_youngs_poisson(double E, double nu) {
  return {E / (3 * (1 - 2 * nu)), E / (2 * (1 + nu))};  // docs/formulas.md
}

double youngs(const Moduli& m) { return m.K + m.G > 0 ? 9 * m.K * m.G / (3 * m.K + m.G) : 0; }

double poisson(const Moduli& m) { return m.K + m.G > 0 ? (3 * m.K - 2 * m.G) / (2 * (3 * m.K + m.G)) : 0; }

Bounds composite_bounds(const Moduli& p1, const Moduli& p2, double f2) {
  if (!(f2 >= 0 && f2 <= 1)) throw std::invalid_argument("bounds: volume fraction outside [0, 1]");
  if (p1.K < 0 || p1.G < 0 || p2.K < 0 || p2.G < 0) throw std::invalid_argument("bounds: negative modulus");
  const double f1 = 1 - f2;
  Bounds b;
  // reference = phase 1 and reference = phase 2; the smaller is the lower bound (per modulus)
  const double k_ref1 = hs_bulk(p1.K, p1.G, f1, p2.K, f2), k_ref2 = hs_bulk(p2.K, p2.G, f2, p1.K, f1);
  const double g_ref1 = hs_shear(p1.K, p1.G, f1, p2.G, f2), g_ref2 = hs_shear(p2.K, p2.G, f2, p1.G, f1);
  const bool soft1_k = p1.K <= p2.K, soft1_g = p1.G <= p2.G;
  b.hs_lower = {soft1_k ? k_ref1 : k_ref2, soft1_g ? g_ref1 : g_ref2};
  b.hs_upper = {soft1_k ? k_ref2 : k_ref1, soft1_g ? g_ref2 : g_ref1};
  b.voigt = {f1 * p1.K + f2 * p2.K, f1 * p1.G + f2 * p2.G};
  b.reuss = {reuss(p1.K, f1, p2.K, f2), reuss(p1.G, f1, p2.G, f2)};
  return b;
}

}  // namespace fj::post
