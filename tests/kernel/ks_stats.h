// Statistics for checking the Weibull bond draws (tests/kernel/test_weibull_stats.cpp,
// bench/weibull_stats.cpp): the one-sample Kolmogorov-Smirnov distance and its p-value for a fully
// specified law, a correlation test, an independence chi-square of pairs of draws, and the tag
// patterns of bonded packings (which pairs of atom IDs a deck actually bonds).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "kolmogorov_smirnov.h"

namespace fj::stats {

// the Kolmogorov-Smirnov distance and p-value (src/common/kolmogorov_smirnov.h)
inline double ks_distance(std::vector<double> f) { return ks::distance(std::move(f)); }
inline double ks_p_value(size_t n, double d) { return ks::p_value(n, d); }

// p-value of a sample of p-values against the uniform law on (0, 1) (they should be uniform).
inline double uniformity_p(const std::vector<double>& p) { return ks_p_value(p.size(), ks_distance(p)); }

// Two-sided p of the Pearson correlation of n pairs of uniforms under independence
// (z = r sqrt(n) is ~ N(0, 1)).
inline double correlation(const std::vector<std::pair<double, double>>& uv) {
  double su = 0, sv = 0, suu = 0, svv = 0, suv = 0;
  for (auto [u, v] : uv) su += u, sv += v, suu += u * u, svv += v * v, suv += u * v;
  const double n = static_cast<double>(uv.size());
  const double cu = suu - su * su / n, cv = svv - sv * sv / n, c = suv - su * sv / n;
  return c / std::sqrt(cu * cv);
}
inline double correlation_p(size_t n, double r) { return std::erfc(std::abs(r) * std::sqrt(static_cast<double>(n)) / std::sqrt(2.0)); }

// Regularized upper incomplete gamma Q(a, x) (series / continued fraction; Numerical Recipes 6.2).
inline double gamma_q(double a, double x) {
  if (x <= 0) return 1;
  const double gln = std::lgamma(a);
  if (x < a + 1) {
    double ap = a, sum = 1 / a, del = sum;
    for (int k = 0; k < 10000; ++k) {
      del *= x / ++ap;
      sum += del;
      if (std::abs(del) < std::abs(sum) * 1e-15) break;
    }
    return 1 - sum * std::exp(-x + a * std::log(x) - gln);
  }
  double b = x + 1 - a, c = 1e300, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < 1e-300) d = 1e-300;
    c = b + an / c;
    if (std::abs(c) < 1e-300) c = 1e-300;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - gln) * h;
}

// Chi-square of the pairs (u, v) on a bins x bins grid against independent uniforms; p-value on
// bins^2 - 1 degrees of freedom (catches non-linear dependence a correlation misses).
inline double pair_grid_p(const std::vector<std::pair<double, double>>& uv, int bins, double* chi2_out = nullptr) {
  std::vector<double> count(bins * bins, 0.0);
  for (auto [u, v] : uv) count[std::min(bins - 1, static_cast<int>(u * bins)) * bins + std::min(bins - 1, static_cast<int>(v * bins))] += 1;
  const double e = static_cast<double>(uv.size()) / (bins * bins);
  double chi2 = 0;
  for (double c : count) chi2 += (c - e) * (c - e) / e;
  if (chi2_out) *chi2_out = chi2;
  return gamma_q(0.5 * (bins * bins - 1), 0.5 * chi2);
}

// ---- tag patterns: the (tag_a, tag_b) pairs a deck bonds
using Bonds = std::vector<std::pair<long, long>>;

// A chain of consecutive IDs: (first + k, first + k + 1).
inline Bonds chain(long n, long first = 1) {
  Bonds b;
  for (long k = 0; k < n; ++k) b.push_back({first + k, first + k + 1});
  return b;
}

// An FCC lattice of c^3 cells with IDs in the order fj_lattice writes them (cell by cell, x
// fastest, 4 atoms a cell), each atom bonded to its 12 nearest neighbours inside the box: every
// atom shares its ID with up to 12 bonds, IDs differ by 1, 2, 3, ~4c, ~4c^2 (the offsets of a
// real packing). About 6 c^3 ... 24 c^3 bonds; the first n are kept (all when n <= 0).
inline Bonds fcc(int c, long n = 0, long first = 1) {
  static const int basis[4][3] = {{0, 0, 0}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};  // half-cell units
  const int g = 2 * c;  // grid of half cells
  std::vector<long> id(static_cast<size_t>(g + 1) * (g + 1) * (g + 1), 0);
  auto at = [&](int x, int y, int z) -> long& { return id[(static_cast<size_t>(z) * (g + 1) + y) * (g + 1) + x]; };
  long next = first;
  for (int z = 0; z < c; ++z)
    for (int y = 0; y < c; ++y)
      for (int x = 0; x < c; ++x)
        for (const auto& s : basis) at(2 * x + s[0], 2 * y + s[1], 2 * z + s[2]) = next++;
  Bonds b;
  static const int nb[6][3] = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};
  for (int z = 0; z < g; ++z)
    for (int y = 0; y < g; ++y)
      for (int x = 0; x < g; ++x) {
        const long a = at(x, y, z);
        if (!a) continue;
        for (const auto& o : nb) {
          const int X = x + o[0], Y = y + o[1], Z = z + o[2];
          if (X < 0 || Y < 0 || Z < 0 || X >= g || Y >= g || Z >= g) continue;
          const long t = at(X, Y, Z);
          if (t) b.push_back({a, t});
          if (n > 0 && static_cast<long>(b.size()) >= n) return b;
        }
      }
  return b;
}

// Pairs of draws (u(a, b), u(a, c)) of two bonds that share the atom a, every bond in at most one
// pair (so the pairs are independent under the null and a chi-square of them is a true one):
// atoms in ID order, each pairing up those of its bonds not yet used.
template <typename U>
std::vector<std::pair<double, double>> shared_atom_pairs(const Bonds& bonds, U u) {
  std::vector<std::pair<long, size_t>> ends;  // (atom, bond)
  for (size_t k = 0; k < bonds.size(); ++k) {
    ends.push_back({bonds[k].first, k});
    ends.push_back({bonds[k].second, k});
  }
  std::sort(ends.begin(), ends.end());
  std::vector<char> used(bonds.size(), 0);
  std::vector<std::pair<double, double>> out;
  for (size_t s = 0; s < ends.size();) {
    size_t e = s;
    long pending = -1;
    while (e < ends.size() && ends[e].first == ends[s].first) {
      const size_t k = ends[e++].second;
      if (used[k]) continue;
      if (pending < 0) { pending = static_cast<long>(k); continue; }
      used[k] = used[pending] = 1;
      out.push_back({u(bonds[pending].first, bonds[pending].second), u(bonds[k].first, bonds[k].second)});
      pending = -1;
    }
    s = e;
  }
  return out;
}

}  // namespace fj::stats
