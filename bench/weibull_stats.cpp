// Are the Weibull bond strengths of fix flatjoint/weibull distributed as the law, independently per
// bond? Draws the uniforms exactly as the add-on does (fj::bond_uniform(seed, tag_a, tag_b), then
// WeibullLaw::quantile) for the tag patterns of real decks and prints, over several seeds, the
// Kolmogorov-Smirnov p-values of u against U(0, 1) and of the strengths against the exact law, and
// the correlation / independence of draws of bonds sharing an atom, of consecutive IDs, and of one
// bond under neighbouring seeds. Under a correct generator every p-value is uniform on (0, 1).
//
//   fj_weibull_stats [max_n=1e7] [seeds=16]
//   fj_weibull_stats --dump FILE SEED M SIGMA0   a bond dump (tags in columns 1-2, strength in the
//                                                14th): re-draws every bond, compares, prints KS
//   fj_weibull_stats --seeds N DUMP...            the bonds (tags) of each dump re-drawn with seeds
//                                                1..N: distribution of the KS p-values per dump, and
//                                                how often several dumps are below 0.05 together
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "ks_stats.h"
#include "weibull.h"

using namespace fj;
using namespace fj::stats;

namespace {

uint64_t seed_of(int k) { return k == 0 ? 4812 : k == 1 ? 15485863 : static_cast<uint64_t>(k) * 7919 + 1; }

void summary(const char* what, const std::vector<double>& p) {
  std::vector<double> s = p;
  std::sort(s.begin(), s.end());
  int below = 0;
  for (double x : s) below += x < 0.05;
  std::printf("  %-44s %2zu seeds: p min %.3g median %.3g max %.3g, %d below 0.05; uniformity of the p's %.3g\n", what,
              s.size(), s.front(), s[s.size() / 2], s.back(), below, uniformity_p(s));
}

int dump_mode(const char* file, uint64_t seed, double m, double sigma0) {
  std::ifstream in(file);
  std::string line;
  std::vector<double> fu, fw;
  long n = 0, mismatch = 0;
  const WeibullLaw law{m, sigma0};
  while (std::getline(in, line)) {
    if (line.empty() || !(std::isdigit(static_cast<unsigned char>(line[0])))) continue;
    std::istringstream s(line);
    std::vector<double> c;
    double x;
    while (s >> x) c.push_back(x);
    if (c.size() < 14) continue;  // TIMESTEP / NUMBER OF ENTRIES / BOX lines
    const long a = static_cast<long>(c[0]), b = static_cast<long>(c[1]);
    const double u = bond_uniform(seed, a, b), t = law.quantile(u);
    if (std::abs(t - c[13]) > 1e-8 * t) ++mismatch;
    fu.push_back(u);
    fw.push_back(law.cdf(c[13]));
    ++n;
  }
  const double du = ks_distance(fu), dw = ks_distance(fw);
  std::printf("%s: %ld bonds, %ld differ from the re-draw; KS of u: D %.5f sqrt(n) D %.3f p %.3g; of t against Weibull(%g, %g): D %.5f p %.3g\n",
              file, n, mismatch, du, std::sqrt(static_cast<double>(n)) * du, ks_p_value(n, du), m, sigma0, dw, ks_p_value(n, dw));
  return mismatch ? 1 : 0;
}

Bonds read_tags(const char* file) {
  std::ifstream in(file);
  std::string line;
  Bonds b;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> c;
    double x;
    while (s >> x) c.push_back(x);
    if (c.size() >= 14) b.push_back({static_cast<long>(c[0]), static_cast<long>(c[1])});
  }
  return b;
}

int seeds_mode(int nseeds, int argc, char** argv) {
  std::vector<Bonds> sets;
  for (int k = 0; k < argc; ++k) sets.push_back(read_tags(argv[k]));
  std::vector<std::vector<double>> p(sets.size());
  std::vector<int> low_count(sets.size() + 1, 0);
  for (int s = 1; s <= nseeds; ++s) {
    int low = 0;
    for (size_t k = 0; k < sets.size(); ++k) {
      std::vector<double> us;
      for (auto [a, b] : sets[k]) us.push_back(bond_uniform(static_cast<uint64_t>(s), a, b));
      p[k].push_back(ks_p_value(us.size(), ks_distance(us)));
      low += p[k].back() < 0.05;
    }
    ++low_count[low];
  }
  for (size_t k = 0; k < sets.size(); ++k) {
    std::printf("%s (%zu bonds): ", argv[k], sets[k].size());
    summary("KS of u, seeds 1..N", p[k]);
  }
  for (size_t l = 0; l <= sets.size(); ++l)
    std::printf("seeds with %zu of the %zu samples below p 0.05: %d of %d\n", l, sets.size(), low_count[l], nseeds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 6 && std::string(argv[1]) == "--dump")
    return dump_mode(argv[2], std::strtoull(argv[3], nullptr, 10), std::atof(argv[4]), std::atof(argv[5]));
  if (argc >= 4 && std::string(argv[1]) == "--seeds") return seeds_mode(std::atoi(argv[2]), argc - 3, argv + 3);
  const long max_n = argc > 1 ? static_cast<long>(std::atof(argv[1])) : 10000000;
  const int nseeds = argc > 2 ? std::atoi(argv[2]) : 16;
  const WeibullLaw laws[] = {{3, 6e6}, {5, 6e6}, {0.5, 1.0}};
  for (long n = 10000; n <= max_n; n *= 10) {
    const int seeds = n >= 10000000 ? std::min(nseeds, 4) : nseeds;
    struct Pattern { const char* name; Bonds b; };
    std::vector<Pattern> pats;
    pats.push_back({"chain (k, k+1)", chain(n)});
    int c = 2;
    while (static_cast<long>(fcc(c).size()) < n) ++c;
    pats.push_back({"FCC lattice (fj_lattice IDs, 12 neighbours)", fcc(c, n)});
    pats.push_back({"FCC lattice, IDs from 2^31 - 1e5", fcc(c, n, 2147483647L - 100000)});
    std::printf("n = %ld (%d seeds)\n", n, seeds);
    for (const Pattern& pat : pats) {
      std::vector<double> pu, pw, pshare, pshare_grid, pcons, pseed;
      double roundtrip = 0;  // max |F(Q(u)) - u| over the laws: the transform is the exact inverse
      for (int k = 0; k < seeds; ++k) {
        const uint64_t seed = seed_of(k);
        auto u = [&](long a, long b) { return bond_uniform(seed, a, b); };
        std::vector<double> us;
        us.reserve(pat.b.size());
        for (auto [a, b] : pat.b) us.push_back(u(a, b));
        pu.push_back(ks_p_value(us.size(), ks_distance(us)));
        for (int l = 0; l < 3; ++l) {
          std::vector<double> f;
          f.reserve(us.size());
          for (double x : us) {
            f.push_back(laws[l].cdf(laws[l].quantile(x)));
            roundtrip = std::max(roundtrip, std::abs(f.back() - x));
          }
          if (l == 0) pw.push_back(ks_p_value(f.size(), ks_distance(f)));
        }
        const auto sh = shared_atom_pairs(pat.b, u);
        pshare.push_back(correlation_p(sh.size(), correlation(sh)));
        pshare_grid.push_back(pair_grid_p(sh, 10));
        std::vector<std::pair<double, double>> cons, sd;
        for (size_t i = 0; i + 1 < us.size(); i += 2) cons.push_back({us[i], us[i + 1]});  // bonds listed next to each other
        for (auto [a, b] : pat.b) sd.push_back({u(a, b), bond_uniform(seed + 1, a, b)});
        pcons.push_back(pair_grid_p(cons, 10));
        pseed.push_back(correlation_p(sd.size(), correlation(sd)));
      }
      std::printf(" %s: %zu bonds\n", pat.name, pat.b.size());
      summary("KS of u against U(0,1)", pu);
      summary("KS of t against Weibull(3, 6e6)", pw);
      std::printf("  max |F(Q(u)) - u| over m = 3, 5, 0.5: %.2g\n", roundtrip);
      summary("corr. of bonds sharing an atom", pshare);
      summary("10x10 chi2 of bonds sharing an atom", pshare_grid);
      summary("10x10 chi2 of successive bonds", pcons);
      summary("corr. of one bond, seeds s and s+1", pseed);
    }
  }
  return 0;
}
