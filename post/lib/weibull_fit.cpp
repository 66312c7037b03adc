#include "weibull_fit.h"

#include "kolmogorov_smirnov.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fj::post {

double WeibullLaw::cdf(double x) const { return x <= 0 ? 0.0 : -std::expm1(-std::pow(x / sigma0, m)); }

double WeibullLaw::density(double x) const {
  if (x <= 0) return 0;
  const double r = std::pow(x / sigma0, m);
  return m / x * r * std::exp(-r);
}

namespace {

// g(m) = sum x^m ln x / sum x^m - 1/m - mean ln x and its derivative, on values scaled by their
// maximum (x^m stays finite for large m; g does not depend on the scale).
void modulus_equation(const std::vector<double>& ln_scaled, double mean_ln, double m, double& g, double& dg) {
  double s0 = 0, s1 = 0, s2 = 0;
  for (double l : ln_scaled) {
    const double w = std::exp(m * l);
    s0 += w, s1 += w * l, s2 += w * l * l;
  }
  g = s1 / s0 - 1 / m - mean_ln;
  dg = s2 / s0 - (s1 / s0) * (s1 / s0) + 1 / (m * m);
}

}  // namespace

WeibullLaw fit_weibull(const std::vector<double>& sample) {
  if (sample.size() < 2) throw std::runtime_error("Weibull fit: needs at least 2 values");
  const double top = *std::max_element(sample.begin(), sample.end());
  std::vector<double> ln_scaled;
  double mean_ln = 0;
  for (double x : sample) {
    if (!(x > 0)) throw std::runtime_error("Weibull fit: a value <= 0 (" + std::to_string(x) + ")");
    ln_scaled.push_back(std::log(x / top));
    mean_ln += ln_scaled.back();
  }
  mean_ln /= static_cast<double>(sample.size());
  if (mean_ln > -1e-12) throw std::runtime_error("Weibull fit: all values equal (a uniform strength, m = inf)");
  // g rises monotonically in m from -inf; start from the moment estimate m ~ 1.2 / CoV and step
  double m = 1, g = 0, dg = 1;
  for (int it = 0; it < 200; ++it) {
    modulus_equation(ln_scaled, mean_ln, m, g, dg);
    double next = m - g / dg;
    if (!(next > 0)) next = 0.5 * m;  // keep m positive
    if (std::abs(next - m) <= 1e-13 * m) { m = next; break; }
    m = next;
  }
  double mean_pow = 0;
  for (double l : ln_scaled) mean_pow += std::exp(m * l);
  mean_pow /= static_cast<double>(sample.size());
  return {m, top * std::pow(mean_pow, 1 / m)};
}

double ks_distance(std::vector<double> sample, const WeibullLaw& law) {
  for (double& x : sample) x = law.cdf(x);
  return fj::ks::distance(std::move(sample));
}

double ks_critical(size_t n, double alpha) { return fj::ks::critical(n, alpha); }

double ks_p_value(size_t n, double d) { return fj::ks::p_value(n, d); }

Histogram density_histogram(const std::vector<double>& sample, int bins) {
  if (sample.empty() || bins < 1) throw std::runtime_error("histogram: no values or no bins");
  const auto [lo_it, hi_it] = std::minmax_element(sample.begin(), sample.end());
  const double lo = *lo_it, hi = *hi_it > *lo_it ? *hi_it : *lo_it + std::max(1.0, std::abs(*lo_it)) * 1e-9;
  const double w = (hi - lo) / bins, n = static_cast<double>(sample.size());
  Histogram h;
  h.count.assign(bins, 0);
  for (double x : sample) h.count[std::min(bins - 1, static_cast<int>((x - lo) / w))]++;
  for (int b = 0; b < bins; ++b) {
    h.low.push_back(lo + b * w), h.high.push_back(lo + (b + 1) * w), h.centre.push_back(lo + (b + 0.5) * w);
    h.density.push_back(static_cast<double>(h.count[b]) / (n * w));
  }
  return h;
}

}  // namespace fj::post
