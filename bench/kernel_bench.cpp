// Cost of one flat-joint bond update in the kernel alone (no LIGGGHTS): prints ns per update.
#include <chrono>
#include <cstdio>
#include <vector>

#include "flatjoint.h"

int main() {
  using namespace fj;
  Material m;
  m.emod = 78e9; m.kratio = 2; m.tensile = 1e12; m.cohesion = 1e12; m.friction_angle = 30;
  m.friction = 0.5; m.radius_multiplier = 1; m.gap = 0;
  const Layout layout(2, 8);
  const int nbonds = 4096;
  std::vector<double> h(nbonds * history_size(layout));
  std::vector<Pair> pairs(nbonds);
  for (int b = 0; b < nbonds; ++b) {
    Pair& p = pairs[b];
    p.x1 = Vec3(0, 0, 0);
    p.x2 = Vec3(2e-3, 1e-5 * (b % 7), -1e-5 * (b % 5));
    p.w1 = Vec3(0.1, 0.2, 0.3); p.w2 = Vec3(-0.2, 0.1, 0.0);
    p.r1 = p.r2 = 1e-3;
    install(BondView(&h[b * history_size(layout)]), layout, p, m.tensile, m.cohesion);
  }
  const BondParams bp = make_params(m, 1e-3, 1e-3);
  const int sweeps = 200;
  double sink = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < sweeps; ++s)
    for (int b = 0; b < nbonds; ++b)
      sink += advance(BondView(&h[b * history_size(layout)]), pairs[b], bp, layout, 1e-8, s).force2.x();
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  printf("kernel: %.1f ns per 16-element bond update (%d updates; checksum %g)\n", ns / (double(sweeps) * nbonds),
         sweeps * nbonds, sink);
  return 0;
}
