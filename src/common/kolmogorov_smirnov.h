// The one-sample Kolmogorov-Smirnov test for a fully specified continuous law (used by fjpost's
// Weibull report and by the tests and benchmark of the Weibull draws): distance, p-value and
// critical value. Plain C++, header only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace fj::ks {

// sup |F_n - F| of n values whose law values F(x_k) are given (sorted inside).
inline double distance(std::vector<double> f) {
  std::sort(f.begin(), f.end());
  const double n = static_cast<double>(f.size());
  double d = 0;
  for (size_t k = 0; k < f.size(); ++k)
    d = std::max({d, f[k] - static_cast<double>(k) / n, static_cast<double>(k + 1) / n - f[k]});
  return d;
}

// Stephens' (1970) scaled statistic lambda = (sqrt(n) + 0.12 + 0.11 / sqrt(n)) d.
inline double stephens_lambda(size_t n, double d) {
  const double r = std::sqrt(static_cast<double>(n));
  return (r + 0.12 + 0.11 / r) * d;
}

// P(D_n >= d): Kolmogorov's Q(lambda) = 2 sum_k (-1)^(k-1) exp(-2 k^2 lambda^2) at Stephens'
// lambda; accurate to ~1e-3 in p for n >= 35.
inline double p_value(size_t n, double d) {
  const double lambda = stephens_lambda(n, d);
  if (lambda < 0.2) return 1;
  double q = 0, sign = 1;
  for (int k = 1; k <= 100; ++k, sign = -sign) {
    const double term = std::exp(-2.0 * k * k * lambda * lambda);
    q += sign * term;
    if (term < 1e-18) break;
  }
  return std::clamp(2 * q, 0.0, 1.0);
}

// The distance that a sample of n reaches with probability alpha (Q(lambda) = alpha, first term).
inline double critical(size_t n, double alpha) {
  return std::sqrt(-0.5 * std::log(0.5 * alpha)) / stephens_lambda(n, 1.0);
}

}  // namespace fj::ks
