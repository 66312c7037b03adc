// Weibull-distributed local bond strengths, reproducible from a seed and two atom IDs.
// Seed D3.1, section 4.1, Eq. 1: P_f(sigma) = 1 - exp(-(sigma / sigma_0)^m).
#pragma once

#include <cstdint>
#include <string>

namespace fj {

struct WeibullLaw {
  double m;      // Weibull modulus (> 0; +infinity: every bond gets sigma_0)
  double scale;  // sigma_0 [Pa] (> 0)

  bool uniform() const;
  double cdf(double x) const;  // P_f(x)
  // Inverse transform: sigma_0 (-ln(1 - u))^(1/m) for u in (0, 1) (docs/formulas.md)
  double quantile(double u) const;
  // sigma_0 Gamma(1 + 1/m), and sqrt(Gamma(1 + 2/m) / Gamma(1 + 1/m)^2 - 1)
  double mean() const;
  double cov() const;
};

// "" if (m, sigma_0) is a valid law, else "keyword value: allowed range".
std::string check(const WeibullLaw& law);

// A uniform number in (0, 1) that depends only on the seed and the unordered pair of atom IDs
// (SplitMix64 finalisers; Steele, Lea & Flood 2014): the same on any number of MPI ranks,
// in any neighbour order and after a restart.
double bond_uniform(uint64_t seed, long tag_a, long tag_b);

}  // namespace fj
