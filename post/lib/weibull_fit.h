// The drawn bond strengths against the Weibull law (seed D3.1, Eq. 1; Fig. 11 top): the law's
// distribution and density, a maximum-likelihood fit, the Kolmogorov-Smirnov distance of a sample
// from a law and its closed-form critical value, and the histogram as a density. docs/fjpost.md.
#pragma once

#include <string>
#include <vector>

namespace fj::post {

struct WeibullLaw {
  double m = 0, sigma0 = 0;  // modulus, scale [Pa]
  double cdf(double x) const;      // P_f = 1 - exp(-(x / sigma0)^m), 0 for x <= 0
  double density(double x) const;  // dP_f / dx [1/Pa]
};

// The maximum-likelihood law of a sample of positive values (Newton on the modulus equation
// sum x^m ln x / sum x^m - 1/m - mean ln x = 0; then sigma0 = (mean x^m)^(1/m)). Throws for fewer
// than 2 values, a value <= 0, or all values equal (no finite modulus).
WeibullLaw fit_weibull(const std::vector<double>& sample);

// sup |F_n(x) - F(x)| of the sample's empirical distribution F_n (sorted inside).
double ks_distance(std::vector<double> sample, const WeibullLaw& law);

// The Kolmogorov-Smirnov critical distance at significance alpha for n values of a fully
// specified law: c(alpha) / (sqrt(n) + 0.12 + 0.11 / sqrt(n)), c(alpha) = sqrt(-ln(alpha / 2) / 2)
// (Stephens 1970; c(0.05) = 1.3581).
double ks_critical(size_t n, double alpha);

// The significance of a distance d for n values (the probability that a sample of the law lies
// that far or farther): Kolmogorov's Q(lambda) = 2 sum_k (-1)^(k-1) exp(-2 k^2 lambda^2) at
// lambda = (sqrt(n) + 0.12 + 0.11 / sqrt(n)) d (Stephens 1970); 1 for lambda < 0.2.
double ks_p_value(size_t n, double d);

// Equal bins over [min, max] of the sample: bin centres and densities (count / (n width)).
struct Histogram {
  std::vector<double> low, high, centre, density;
  std::vector<long> count;
};
Histogram density_histogram(const std::vector<double>& sample, int bins);

}  // namespace fj::post
