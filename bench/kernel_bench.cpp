// Cost of one flat-joint bond update in the kernel alone (no LIGGGHTS): ns per update of a
// 16-element bond, intact (one at a time, advance()), and damaged ones through the element loop:
// brittle elements failed and closed (friction), half of them failed, and softening elements
// (flatjointFractureEnergy) on their damaged secant and loading along their law; the same
// bonds side by side in interleaved rounds.      usage: fj_kernel_bench [ROUNDS=5 [CASE]]
// (CASE: the index of one case to run alone, 0-4, e.g. under perf record)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "flatjoint.h"

using namespace fj;

namespace {

constexpr int kBonds = 2048;

Material material(bool softening) {
  Material m;
  m.emod = 78e9, m.kratio = 2, m.tensile = 6e6, m.cohesion = 12e6, m.friction_angle = 30, m.friction = 0.5;
  if (softening) m.fracture_energy = 5, m.shear_fracture_energy = 25;
  return m;
}

struct Case {
  std::string name;
  Material m;
  std::vector<double> h;
  std::vector<Pair> p;
  BondParams bp{};
  double wiggle = 0;  // amplitude of the opening's oscillation per sweep [m]
  double best = 1e300;
};

// A case's bonds, opened (along the normal) to `open` and pressed back to `back` to set their state.
Case make(const std::string& name, bool softening, double open, double back, double wiggle) {
  Case c{name, material(softening), {}, {}, {}, wiggle};
  const Layout layout(2, 8);
  const int hs = history_size(layout, true);
  c.h.assign(static_cast<size_t>(kBonds) * hs, 0.0);
  c.bp = make_params(c.m, 1e-3, 1e-3);
  for (int b = 0; b < kBonds; ++b) {
    Pair p;
    p.x1 = Vec3::Zero();
    p.x2 = Vec3(2e-3, 1e-6 * (b % 7), -1e-6 * (b % 5));
    p.w1 = Vec3::Zero();
    p.w2 = Vec3(0, 0, 1e-3 * (b % 3));  // a little bending
    p.r1 = p.r2 = 1e-3;
    const BondView v(&c.h[static_cast<size_t>(b) * hs]);
    install(v, layout, p, c.m.tensile, c.m.cohesion);
    const Vec3 n = p.x2.normalized(), x0 = p.x2;
    for (int k = 1; k <= 200; ++k) {  // to `open`, then back to `back`
      p.x2 = x0 + (k <= 100 ? open * k / 100 : open + (back - open) * (k - 100) / 100) * n;
      advance(v, p, c.bp, layout, 1e-8, k);
    }
    c.p.push_back(p);
  }
  return c;
}

double sweep(Case& c, int sweeps, double& sink) {
  const Layout layout(2, 8);
  const int hs = history_size(layout, true);
  std::vector<double> h = c.h;  // the same start every round
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < sweeps; ++s) {
    const double d = c.wiggle * ((s % 2) ? 1.0 : -1.0);
    for (int b = 0; b < kBonds; ++b) {
      Pair p = c.p[b];
      p.x2 += d * p.x2.normalized();
      sink += advance(BondView(&h[static_cast<size_t>(b) * hs]), p, c.bp, layout, 1e-8, 1000 + s).force2.x();
    }
  }
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
         (static_cast<double>(sweeps) * kBonds);
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 5;
  const int only = argc > 2 ? std::atoi(argv[2]) : -1;  // one case alone (its index), e.g. for perf record
  const double u0 = 6e6 * 2e-3 / 78e9;  // tensile onset t L / E* [m]
  std::vector<Case> cases;
  cases.push_back(make("intact", false, 0.3 * u0, 0.3 * u0, 0.01 * u0));
  cases.push_back(make("brittle, 16 failed, closed (friction)", false, 3 * u0, -0.5 * u0, 0.01 * u0));
  cases.push_back(make("brittle, 16 failed, open", false, 3 * u0, 2 * u0, 0.01 * u0));
  cases.push_back(make("softening, 16 on the secant", true, 4 * u0, 2 * u0, 0.01 * u0));
  cases.push_back(make("softening, 16 loading along the law", true, 4 * u0, 4 * u0, 0.0));
  for (Case& c : cases) c.bp = make_params(c.m, 1e-3, 1e-3);  // (BondParams point at their material: here now)
  double sink = 0;
  for (int r = 0; r < rounds; ++r)
    for (Case& c : cases) {
      if (only >= 0 && &c != &cases[only]) continue;
      if (c.wiggle == 0) {  // loading: every sweep opens a little more (a fresh copy per round)
        const Layout layout(2, 8);
        const int hs = history_size(layout, true);
        std::vector<double> h = c.h;
        const auto t0 = std::chrono::steady_clock::now();
        for (int s = 0; s < 20; ++s)
          for (int b = 0; b < kBonds; ++b) {
            Pair p = c.p[b];
            p.x2 += (0.002 * u0 * (s + 1)) * p.x2.normalized();
            sink += advance(BondView(&h[static_cast<size_t>(b) * hs]), p, c.bp, layout, 1e-8, 1000 + s).force2.x();
          }
        c.best = std::min(c.best, std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
                                      (20.0 * kBonds));
      } else {
        c.best = std::min(c.best, sweep(c, 20, sink));
      }
    }
  printf("kernel: ns per 16-element bond update, best of %d interleaved rounds (%d bonds; checksum %g)\n", rounds, kBonds,
         sink);
  for (const Case& c : cases)
    if (only < 0) printf("  %-40s %8.1f ns  x %.2f intact  x %.2f brittle closed\n", c.name.c_str(), c.best, c.best / cases[0].best,
           c.best / cases[1].best);
  if (only >= 0) printf("  %-40s %8.1f ns\n", cases[only].name.c_str(), cases[only].best);
  return 0;
}
