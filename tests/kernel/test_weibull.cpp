// Weibull bond strengths against the law (seed D3.1 Eq. 1; docs/formulas.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "weibull.h"

using namespace fj;

namespace {
// Draws over n synthetic bonds (consecutive tag pairs of a chain), sorted.
std::vector<double> draw(const WeibullLaw& law, uint64_t seed, int n) {
  std::vector<double> v(n);
  for (int k = 0; k < n; ++k) v[k] = law.quantile(bond_uniform(seed, k + 1, k + 2));
  std::sort(v.begin(), v.end());
  return v;
}
double ks_distance(const std::vector<double>& sorted, const WeibullLaw& law) {
  const double n = static_cast<double>(sorted.size());
  double d = 0;
  for (size_t k = 0; k < sorted.size(); ++k) {
    const double f = law.cdf(sorted[k]);
    d = std::max({d, f - k / n, (k + 1) / n - f});
  }
  return d;
}
}  // namespace

TEST_CASE("Weibull draws follow the law: KS below the 1 % critical value, mean and CoV", "[weibull]") {
  const int n = 20000;
  for (double m : {3.0, 5.0}) {
    const WeibullLaw law{m, 6e6};
    const std::vector<double> v = draw(law, 4812, n);
    double sum = 0, sum2 = 0;
    for (double x : v) {
      sum += x;
      sum2 += x * x;
    }
    const double mean = sum / n, cov = std::sqrt(sum2 / n - mean * mean) / mean;
    INFO("m = " << m << ": KS " << ks_distance(v, law) << " (1 % critical " << 1.63 / std::sqrt(n)
                << "), mean " << mean << " vs " << law.mean() << ", CoV " << cov << " vs " << law.cov());
    CHECK(ks_distance(v, law) < 1.63 / std::sqrt(n));
    CHECK(mean == Approx(law.mean()).epsilon(0.02));
    CHECK(cov == Approx(law.cov()).epsilon(0.02));
  }
}

TEST_CASE("Weibull law: closed-form mean of docs/formulas.md", "[weibull]") {
  CHECK(WeibullLaw{3, 6e6}.mean() == Approx(5.36e6).epsilon(1e-3));  // sigma_0 Gamma(4/3)
  CHECK(WeibullLaw{5, 6e6}.mean() == Approx(5.51e6).epsilon(1e-3));  // sigma_0 Gamma(6/5)
}

TEST_CASE("m = inf gives exactly sigma_0", "[weibull]") {
  const WeibullLaw law{std::numeric_limits<double>::infinity(), 6e6};
  for (int k = 0; k < 1000; ++k) CHECK(law.quantile(bond_uniform(1, k, k + 7)) == 6e6);
  CHECK(law.cov() == 0);
}

TEST_CASE("bond draws depend only on the seed and the unordered pair of IDs", "[weibull]") {
  CHECK(bond_uniform(7, 12, 99) == bond_uniform(7, 99, 12));
  CHECK(bond_uniform(7, 12, 99) != bond_uniform(8, 12, 99));
  CHECK(bond_uniform(7, 12, 99) != bond_uniform(7, 12, 100));
  for (int k = 0; k < 10000; ++k) {
    const double u = bond_uniform(3, k, 2 * k + 1);
    CHECK((u > 0 && u < 1));
  }
}

TEST_CASE("Weibull parameters are checked with the keyword", "[weibull]") {
  CHECK(check(WeibullLaw{5, 6e6}).empty());
  CHECK(check(WeibullLaw{0, 6e6}) == "m 0: must be > 0 (or inf)");
  CHECK(check(WeibullLaw{-2, 6e6}) == "m -2: must be > 0 (or inf)");
  CHECK(check(WeibullLaw{5, 0}) == "sigma0 0: must be > 0");
}
