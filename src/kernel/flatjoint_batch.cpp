// The batched kernel for this machine: flatjoint_batch_impl.h with SSE2 lanes (or plain arrays)
// and, on x86-64, with AVX2 lanes where the processor has AVX2 (the same bits either way).
#include <string>

#define FJ_LANES_NS base_lanes
#include "flatjoint_batch_impl.h"
#undef FJ_LANES_NS
#if defined(__x86_64__) && !defined(FJ_NO_SIMD)
#define FJ_HAVE_AVX2_BATCH 1
#define FJ_LANES_AVX 1
#define FJ_LANES_NS avx2_lanes
#include "flatjoint_batch_impl.h"
#undef FJ_LANES_NS
#undef FJ_LANES_AVX
#endif

namespace fj {

namespace {
using Batch = unsigned (*)(const BondView*, const Pair*, const BondParams*, int, const Layout&, double, Result*);
bool has_avx2() {
#ifdef FJ_HAVE_AVX2_BATCH
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}
const char* base_name() {
#if defined(__SSE2__) && !defined(FJ_NO_SIMD)
  return "sse2";
#else
  return "scalar";
#endif
}
struct Choice {
  Batch batch;
  const char* name;
};
Choice& choice() {
#ifdef FJ_HAVE_AVX2_BATCH
  static Choice c = has_avx2() ? Choice{&avx2_lanes::advance_lanes, "avx2"} : Choice{&base_lanes::advance_lanes, base_name()};
#else
  static Choice c{&base_lanes::advance_lanes, base_name()};
#endif
  return c;
}
}  // namespace

unsigned advance_intact(const BondView* b, const Pair* p, const BondParams* bp, int n, const Layout& layout,
                        double dt, Result* r) {
  return choice().batch(b, p, bp, n, layout, dt, r);
}

const char* batch_lanes() { return choice().name; }

bool use_batch_lanes(const std::string& name) {
  if (name == base_name()) {
    choice() = Choice{&base_lanes::advance_lanes, base_name()};
    return true;
  }
#ifdef FJ_HAVE_AVX2_BATCH
  if (name == "avx2" && has_avx2()) {
    choice() = Choice{&avx2_lanes::advance_lanes, "avx2"};
    return true;
  }
#endif
  return false;
}

void make_params(const Material* const* m, const double* tan_phi, const double* r1, const double* r2, int n,
                 BondParams* out) {
  using namespace base_lanes;
  if (n <= 0) return;
  auto k = [n](int l) { return l < n ? l : 0; };
  const D a = gather([&](int l) { return r1[k(l)]; });
  const D b = gather([&](int l) { return r2[k(l)]; });
  const D kn = gather([&](int l) { return m[k(l)]->emod; }) / (a + b);  // as make_params
  const D ks = kn / gather([&](int l) { return m[k(l)]->kratio; });
  for (int l = 0; l < n; ++l) {
    out[l].kn = lane(kn, l);
    out[l].ks = lane(ks, l);
    out[l].rb = m[l]->radius_multiplier * std::min(r1[l], r2[l]);
    out[l].tan_phi = tan_phi[l];
    out[l].mu = m[l]->friction;
  }
}

}  // namespace fj
