// The Weibull bond draws as a generator: uniform, independent between bonds that share an atom,
// between bonds listed next to each other and between seeds, for the tag patterns of real decks
// (a chain of consecutive IDs; an FCC lattice numbered as fj_lattice numbers it, 12 bonds an atom;
// the same with IDs near 2^31). Fixed seeds, so deterministic; every p-value must exceed 1e-4
// (a correct generator fails one such check with probability 1e-4), and the p-values of one check
// over the seeds must themselves be uniform (p > 1e-4). bench/weibull_stats.cpp runs the same
// checks to 1e7 bonds and re-draws stored bond dumps.
#include <catch2/catch.hpp>

#include "ks_stats.h"
#include "weibull.h"

using namespace fj;
using namespace fj::stats;

namespace {
constexpr double kLevel = 1e-4;
const uint64_t kSeeds[] = {4812, 15485863, 1, 2, 3, 1000003, 9223372036854775807ull, 0x5DEECE66Dull};

std::vector<std::pair<const char*, Bonds>> patterns() {
  return {{"chain", chain(60000)}, {"fcc 16^3", fcc(16)}, {"fcc 14^3 from 2^31 - 1e5", fcc(14, 0, 2147483647L - 100000)}};
}
}  // namespace

TEST_CASE("Weibull draws: KS of u and of t = Q(u) against the exact law, per seed and over seeds", "[weibull][stats]") {
  const WeibullLaw law{3, 6e6};
  for (const auto& [name, bonds] : patterns()) {
    std::vector<double> pu;
    for (uint64_t seed : kSeeds) {
      std::vector<double> u, f;
      double roundtrip = 0;
      for (auto [a, b] : bonds) {
        u.push_back(bond_uniform(seed, a, b));
        f.push_back(law.cdf(law.quantile(u.back())));
        roundtrip = std::max(roundtrip, std::abs(f.back() - u.back()));
      }
      CHECK(roundtrip < 1e-14);  // F(Q(u)) = u: the transform is the exact inverse of the law
      const double p = ks_p_value(u.size(), ks_distance(u)), pt = ks_p_value(f.size(), ks_distance(f));
      INFO(name << ", seed " << seed << ": " << u.size() << " bonds, KS p of u " << p << ", of t " << pt);
      CHECK(p > kLevel);
      CHECK(pt > kLevel);
      pu.push_back(p);
    }
    INFO(name << ": uniformity of the " << pu.size() << " p-values " << uniformity_p(pu));
    CHECK(uniformity_p(pu) > kLevel);
  }
}

TEST_CASE("Weibull draws: bonds sharing an atom, successive bonds and neighbouring seeds are independent", "[weibull][stats]") {
  for (const auto& [name, bonds] : patterns()) {
    std::vector<double> p_share;
    for (uint64_t seed : kSeeds) {
      auto u = [&](long a, long b) { return bond_uniform(seed, a, b); };
      const auto share = shared_atom_pairs(bonds, u);
      std::vector<std::pair<double, double>> next, seeds;
      for (size_t k = 0; k + 1 < bonds.size(); k += 2)
        next.push_back({u(bonds[k].first, bonds[k].second), u(bonds[k + 1].first, bonds[k + 1].second)});
      for (auto [a, b] : bonds) seeds.push_back({u(a, b), bond_uniform(seed + 1, a, b)});
      const double pr = correlation_p(share.size(), correlation(share)), pg = pair_grid_p(share, 10),
                   pn = pair_grid_p(next, 10), ps = correlation_p(seeds.size(), correlation(seeds)), pgs = pair_grid_p(seeds, 10);
      INFO(name << ", seed " << seed << ": " << share.size() << " pairs sharing an atom: correlation p " << pr
                << ", 10 x 10 chi-square p " << pg << "; successive bonds p " << pn << "; seeds s, s+1: correlation p " << ps
                << ", chi-square p " << pgs);
      CHECK(pr > kLevel);
      CHECK(pg > kLevel);
      CHECK(pn > kLevel);
      CHECK(ps > kLevel);
      CHECK(pgs > kLevel);
      p_share.push_back(pg);
    }
    INFO(name << ": uniformity of the shared-atom chi-square p-values " << uniformity_p(p_share));
    CHECK(uniformity_p(p_share) > kLevel);
  }
}

TEST_CASE("Weibull statistics: the checks themselves reject what they should", "[weibull][stats]") {
  // a KS of a shifted sample, a correlated pair, a chi-square of pairs tied by u' = frac(u + 1/2)
  std::vector<double> shifted;
  std::vector<std::pair<double, double>> corr, tied;
  for (int k = 0; k < 20000; ++k) {
    const double u = bond_uniform(4812, k, k + 1), v = bond_uniform(4812, k, k + 2);
    shifted.push_back(std::min(1.0, u * 1.03));
    corr.push_back({u, 0.9 * u + 0.1 * v});
    tied.push_back({u, std::fmod(u + 0.5, 1.0)});
  }
  CHECK(ks_p_value(shifted.size(), ks_distance(shifted)) < 1e-6);
  CHECK(correlation_p(corr.size(), correlation(corr)) < 1e-6);
  CHECK(pair_grid_p(tied, 10) < 1e-6);
  CHECK(correlation_p(tied.size(), correlation(tied)) < 1.0);  // (nearly uncorrelated, yet rejected by the grid)
  const double r = std::sqrt(1000.0);
  CHECK(ks_p_value(1000, 1.6276 / (r + 0.12 + 0.11 / r)) == Approx(0.01).epsilon(1e-3));  // Stephens' 1 % value
  CHECK(gamma_q(49.5, 49.5) == Approx(0.48110).epsilon(1e-4));  // chi-square, 99 dof, at 99
  CHECK(fcc(4).size() == 1176u);  // 4^3 cells: 256 atoms, their nearest-neighbour pairs inside the cells
}
