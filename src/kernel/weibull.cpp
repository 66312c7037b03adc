#include "weibull.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fj {

namespace {
uint64_t splitmix64(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

bool WeibullLaw::uniform() const { return std::isinf(m); }

double WeibullLaw::cdf(double x) const {
  if (x <= 0) return 0;
  if (uniform()) return x >= scale ? 1.0 : 0.0;
  return 1.0 - std::exp(-std::pow(x / scale, m));  // seed Eq. 1
}

double WeibullLaw::quantile(double u) const {
  if (uniform()) return scale;
  return scale * std::pow(-std::log1p(-u), 1.0 / m);  // t = sigma_0 (-ln(1 - U))^(1/m)
}

double WeibullLaw::mean() const {
  if (uniform()) return scale;
  return scale * std::tgamma(1.0 + 1.0 / m);
}

double WeibullLaw::cov() const {
  if (uniform()) return 0;
  const double g1 = std::tgamma(1.0 + 1.0 / m), g2 = std::tgamma(1.0 + 2.0 / m);
  return std::sqrt(std::max(0.0, g2 / (g1 * g1) - 1.0));
}

std::string check(const WeibullLaw& law) {
  if (std::isnan(law.m) || !(law.m > 0)) return "m " + fmt(law.m) + ": must be > 0 (or inf)";
  if (!std::isfinite(law.scale) || !(law.scale > 0)) return "sigma0 " + fmt(law.scale) + ": must be > 0";
  return "";
}

double bond_uniform(uint64_t seed, long tag_a, long tag_b) {
  const uint64_t lo = static_cast<uint64_t>(std::min(tag_a, tag_b));
  const uint64_t hi = static_cast<uint64_t>(std::max(tag_a, tag_b));
  const uint64_t z = splitmix64(splitmix64(seed) ^ splitmix64(lo * 0x100000001B3ull + hi));
  return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;  // strictly inside (0, 1)
}

}  // namespace fj
