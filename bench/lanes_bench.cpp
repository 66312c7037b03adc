// The intact bond update side by side: one bond at a time (advance()), the kernel's lanes
// (simd/lanes.h: SSE2 pairs, AVX2), and the same law templates on xsimd's AVX2 batch (Debian's
// libxsimd-dev 8.1), measured in interleaved rounds on the same bonds; each lane set checked equal
// to advance() bit for bit. This file is compiled for avx2 (it runs only where the processor has
// it) so that xsimd's AVX2 batch exists; the kernel's own lanes are chosen at run time as always.
//   usage: fj_lanes_bench [BONDS=4096] [SWEEPS=200] [ROUNDS=7]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "flatjoint.h"
#include "law/element.h"
#include "law/intact.h"
#include "law/kinematics.h"
#include "law/thermal.h"

#if defined(FJ_WITH_XSIMD)
#include <xsimd/xsimd.hpp>
namespace fj::xsimd_lanes {
// xsimd's AVX2 batch as the law's number type: four lanes, make_lanes, lane(v, l), bits(mask)
using Lanes = xsimd::batch<double, xsimd::avx2>;
inline Lanes make_lanes(double a, double b, double c, double d) { return Lanes({a, b, c, d}); }
inline double lane(const Lanes& v, int l) {
  alignas(32) double t[4];
  v.store_aligned(t);
  return t[l];
}
inline unsigned bits(const xsimd::batch_bool<double, xsimd::avx2>& m) {
  return static_cast<unsigned>(_mm256_movemask_pd(m));
}
}  // namespace fj::xsimd_lanes
#undef FJ_LAW_INLINE
#define FJ_LAW_INLINE
namespace fj::xsimd_law {
using xsimd_lanes::bits;
using law::rest_length;
#include "law/number.inl"
#include "law/element.inl"
#include "law/kinematics.inl"
#include "law/intact.inl"
}  // namespace fj::xsimd_law
namespace fj::xsimd_lanes {
namespace law = fj::xsimd_law;
#include "flatjoint_batch_impl.h"
}  // namespace fj::xsimd_lanes
#endif

using namespace fj;

namespace {

struct Bonds {
  std::vector<double> h;
  std::vector<Pair> p;
  std::vector<BondParams> bp;
};

Bonds make_bonds(int n, const Layout& layout) {
  Material m;
  m.emod = 78e9, m.kratio = 2, m.tensile = 1e12, m.cohesion = 1e12, m.friction_angle = 30, m.friction = 0.5;
  Bonds s;
  s.h.assign(static_cast<size_t>(n) * history_size(layout), 0.0);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int b = 0; b < n; ++b) {
    Pair p;
    p.r1 = 1e-3 * (1 + 0.2 * u(rng));
    p.r2 = 1e-3 * (1 + 0.2 * u(rng));
    p.x1 = Vec3(u(rng), u(rng), u(rng)) * 1e-2;
    p.x2 = p.x1 + (p.r1 + p.r2) * Vec3(u(rng), u(rng), u(rng)).normalized();
    p.w1 = Vec3(u(rng), u(rng), u(rng)) * 10.0;
    p.w2 = Vec3(u(rng), u(rng), u(rng)) * 10.0;
    install(BondView(&s.h[b * history_size(layout)]), layout, p, m.tensile, m.cohesion);
    s.p.push_back(p);
    s.bp.push_back(make_params(m, p.r1, p.r2));
  }
  return s;
}

using Batch = unsigned (*)(const BondView*, const Pair*, const BondParams*, int, const Layout&, double, Result*);

// ns per bond update of `sweeps` passes over the bonds, and a checksum of the forces
double time_batch(Bonds s, const Layout& layout, int sweeps, Batch batch, double& sum) {
  const int n = static_cast<int>(s.p.size()), hs = history_size(layout);
  sum = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int sw = 0; sw < sweeps; ++sw)
    for (int b = 0; b < n; b += kBatch) {
      BondView v[kBatch] = {BondView(&s.h[b * hs]), BondView(&s.h[(b + 1) * hs]), BondView(&s.h[(b + 2) * hs]),
                            BondView(&s.h[(b + 3) * hs])};
      Result r[kBatch];
      const unsigned done = batch ? batch(v, &s.p[b], &s.bp[b], kBatch, layout, 1e-8, r) : 0;
      for (int l = 0; l < kBatch; ++l) {
        if (!((done >> l) & 1u)) r[l] = advance(v[l], s.p[b + l], s.bp[b + l], layout, 1e-8, sw);
        sum += r[l].force2.x() + r[l].torque1.y();
      }
    }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  return ns / (static_cast<double>(sweeps) * n);
}

unsigned kernel_lanes(const BondView* b, const Pair* p, const BondParams* bp, int n, const Layout& l, double dt,
                      Result* r) {
  return advance_intact(b, p, bp, n, l, dt, r);
}

}  // namespace

int main(int argc, char** argv) {
  const int nbonds = (argc > 1 ? std::atoi(argv[1]) : 4096) / kBatch * kBatch;
  const int sweeps = argc > 2 ? std::atoi(argv[2]) : 200;
  const int rounds = argc > 3 ? std::atoi(argv[3]) : 7;
  const Layout layout(2, 8);
  const Bonds bonds = make_bonds(nbonds, layout);
  struct Case {
    std::string name;
    std::string lanes;  // kernel lanes to select ("" none)
    Batch batch;
    double best = 1e300, sum = 0;
  };
  std::vector<Case> cases = {{"one bond at a time, advance()", "", nullptr}};
  for (const char* l : {"sse2", "avx2", "scalar"})
    if (use_batch_lanes(l)) cases.push_back({std::string("kernel lanes ") + l, l, &kernel_lanes});
#if defined(FJ_WITH_XSIMD)
  cases.push_back({"xsimd 8.1 batch<double, avx2>", "", &xsimd_lanes::advance_lanes});
#endif
  for (int r = 0; r < rounds; ++r)
    for (Case& c : cases) {
      if (!c.lanes.empty()) use_batch_lanes(c.lanes);
      double sum = 0;
      c.best = std::min(c.best, time_batch(bonds, layout, sweeps, c.batch, sum));
      c.sum = sum;
    }
  printf("intact bond updates, 2 x 8 elements, %d bonds x %d sweeps, best of %d interleaved rounds\n", nbonds, sweeps,
         rounds);
  int status = 0;
  for (const Case& c : cases) {
    const bool same = std::memcmp(&c.sum, &cases[0].sum, sizeof(double)) == 0;
    printf("  %-34s %7.2f ns per bond update  x %.3f of one at a time  %s\n", c.name.c_str(), c.best,
           c.best / cases[0].best, same ? "same bits" : "DIFFERENT BITS");
    if (!same) status = 1;
  }
  return status;
}
