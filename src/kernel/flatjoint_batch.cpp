// The batched kernel for this machine: flatjoint_batch_impl.h on the SSE2 lanes (or plain arrays)
// and, on x86-64, on the AVX2 lanes where the processor has AVX2 (the same bits either way).
//
// Each lane set compiles the law's templates (law/*.inl) again, in a namespace of its own, with the
// inline hint (FJ_LAW_INLINE) that measured fastest for it (bench/lanes_bench.cpp): SSE2 none (one
// function spills its 2-register values), AVX2 always. The AVX2 copy is compiled inside a
// `#pragma GCC target("avx2")` region, so that it and the lanes it runs on are avx2 code that
// nothing else calls, while the headers included before the region (Eigen, the bond state) stay
// baseline code (the pattern of Google Highway's per-target namespaces).
#include <string>

#include "flatjoint.h"
#include "law/element.h"
#include "law/intact.h"
#include "law/kinematics.h"
#include "law/thermal.h"
#include "simd/lanes.h"

#undef FJ_LAW_INLINE
#define FJ_LAW_INLINE
namespace fj::law_base {
using law::rest_length;
#include "law/number.inl"
#include "law/element.inl"
#include "law/kinematics.inl"
#include "law/intact.inl"
}  // namespace fj::law_base

namespace fj::base_lanes {
#if defined(FJ_HAVE_SSE2_LANES)
using Lanes = simd::Sse2x4;
#else
using Lanes = simd::Scalar4;
#endif
inline Lanes make_lanes(double a, double b, double c, double d) { return Lanes::of(a, b, c, d); }
namespace law = fj::law_base;
#include "flatjoint_batch_impl.h"
}  // namespace fj::base_lanes

#if defined(__x86_64__) && !defined(FJ_NO_SIMD)
#define FJ_HAVE_AVX2_BATCH 1
#undef FJ_LAW_INLINE
#define FJ_LAW_INLINE inline __attribute__((always_inline))
#pragma GCC push_options
#pragma GCC target("avx2")
#include "simd/lanes_avx2.h"
namespace fj::law_avx2 {
using law::rest_length;
#include "law/number.inl"
#include "law/element.inl"
#include "law/kinematics.inl"
#include "law/intact.inl"
}  // namespace fj::law_avx2
namespace fj::avx2_lanes {
using Lanes = simd::Avx2x4;
inline Lanes make_lanes(double a, double b, double c, double d) { return Lanes::of(a, b, c, d); }
namespace law = fj::law_avx2;
#include "flatjoint_batch_impl.h"
}  // namespace fj::avx2_lanes
#pragma GCC pop_options
#endif
#undef FJ_LAW_INLINE
#define FJ_LAW_INLINE inline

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
#if defined(FJ_HAVE_SSE2_LANES)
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
  using base_lanes::gather;
  using base_lanes::Lanes;
  if (n <= 0) return;
  auto k = [n](int l) { return l < n ? l : 0; };
  const Lanes kn = law::normal_stiffness<Lanes>(gather([&](int l) { return m[k(l)]->emod; }),
                                                gather([&](int l) { return r1[k(l)]; }),
                                                gather([&](int l) { return r2[k(l)]; }));
  const Lanes ks = law::shear_stiffness<Lanes>(kn, gather([&](int l) { return m[k(l)]->kratio; }));
  for (int l = 0; l < n; ++l) out[l] = make_params(*m[l], tan_phi[l], r1[l], r2[l], lane(kn, l), lane(ks, l));
}

}  // namespace fj
