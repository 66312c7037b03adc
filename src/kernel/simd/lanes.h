// Four doubles side by side, for the batched kernel (flatjoint_batch.cpp): the law's templates
// (src/kernel/law/*.inl) are written once on a number type T, and run on double (one bond) and on
// these lanes (four bonds at once). Every lane operation is the scalar IEEE operation, so a lane
// gives to the last bit what the scalar code gives (no fused multiply-adds: -ffp-contract=off).
//
// A lane value converts implicitly from a double (the value in every lane), so the law's
// expressions mix them as they mix doubles; L::of(a, b, c, d) sets the four lanes, lane(v, l)
// reads one. Comparisons give masks of the same type (all bits
// set: true); bits() packs a mask into one bit per lane.
//   Sse2x4   two SSE2 registers (every x86-64)
//   Scalar4  plain arrays (any other processor)
//   Avx2x4   one AVX register: simd/lanes_avx2.h, compiled for the avx2 target only
#pragma once

#include <cmath>

#if defined(__SSE2__) && !defined(FJ_NO_SIMD)
#define FJ_HAVE_SSE2_LANES 1
#include <emmintrin.h>
#endif

namespace fj::simd {

#define FJ_SSE2 inline __attribute__((always_inline))
#if defined(FJ_HAVE_SSE2_LANES)
struct Sse2x4 {
  __m128d lo, hi;
  Sse2x4() = default;
  Sse2x4(__m128d l, __m128d h) : lo(l), hi(h) {}
  Sse2x4(double v) : lo(_mm_set1_pd(v)), hi(_mm_set1_pd(v)) {}  // NOLINT: broadcast, as for doubles
  static Sse2x4 of(double a, double b, double c, double d) { return {_mm_set_pd(b, a), _mm_set_pd(d, c)}; }
};
FJ_SSE2 double lane(const Sse2x4& v, int l) {
  const __m128d h = l < 2 ? v.lo : v.hi;
  return _mm_cvtsd_f64((l & 1) ? _mm_unpackhi_pd(h, h) : h);
}
#define FJ_SSE2_OP(op, fn) \
  FJ_SSE2 Sse2x4 operator op(const Sse2x4& a, const Sse2x4& b) { return {fn(a.lo, b.lo), fn(a.hi, b.hi)}; }
FJ_SSE2_OP(+, _mm_add_pd)
FJ_SSE2_OP(-, _mm_sub_pd)
FJ_SSE2_OP(*, _mm_mul_pd)
FJ_SSE2_OP(/, _mm_div_pd)
FJ_SSE2_OP(&, _mm_and_pd)
FJ_SSE2_OP(<, _mm_cmplt_pd)  // ordered: NaN gives false
FJ_SSE2_OP(>, _mm_cmpgt_pd)
#undef FJ_SSE2_OP
FJ_SSE2 Sse2x4 operator-(const Sse2x4& a) { return {_mm_xor_pd(a.lo, _mm_set1_pd(-0.0)), _mm_xor_pd(a.hi, _mm_set1_pd(-0.0))}; }
FJ_SSE2 Sse2x4 sqrt(const Sse2x4& a) { return {_mm_sqrt_pd(a.lo), _mm_sqrt_pd(a.hi)}; }
FJ_SSE2 Sse2x4 fabs(const Sse2x4& a) {
  return {_mm_andnot_pd(_mm_set1_pd(-0.0), a.lo), _mm_andnot_pd(_mm_set1_pd(-0.0), a.hi)};
}
FJ_SSE2 unsigned bits(const Sse2x4& mask) {
  return static_cast<unsigned>(_mm_movemask_pd(mask.lo) | (_mm_movemask_pd(mask.hi) << 2));
}
#undef FJ_SSE2
#endif

struct Scalar4 {
  double v[4];
  Scalar4() = default;
  Scalar4(double x) : v{x, x, x, x} {}  // NOLINT: broadcast, as for doubles
  static Scalar4 of(double a, double b, double c, double d) {
    Scalar4 r;
    r.v[0] = a, r.v[1] = b, r.v[2] = c, r.v[3] = d;
    return r;
  }
};
inline double lane(const Scalar4& a, int l) { return a.v[l]; }
#define FJ_SCALAR_OP(op) \
  inline Scalar4 operator op(const Scalar4& a, const Scalar4& b) { \
    return Scalar4::of(a.v[0] op b.v[0], a.v[1] op b.v[1], a.v[2] op b.v[2], a.v[3] op b.v[3]); }
FJ_SCALAR_OP(+)
FJ_SCALAR_OP(-)
FJ_SCALAR_OP(*)
FJ_SCALAR_OP(/)
#undef FJ_SCALAR_OP
// masks: 1 true, 0 false
#define FJ_SCALAR_CMP(op) \
  inline Scalar4 operator op(const Scalar4& a, const Scalar4& b) { \
    return Scalar4::of(a.v[0] op b.v[0], a.v[1] op b.v[1], a.v[2] op b.v[2], a.v[3] op b.v[3]); }
FJ_SCALAR_CMP(<)
FJ_SCALAR_CMP(>)
#undef FJ_SCALAR_CMP
inline Scalar4 operator&(const Scalar4& a, const Scalar4& b) {
  return Scalar4::of(a.v[0] != 0 && b.v[0] != 0, a.v[1] != 0 && b.v[1] != 0, a.v[2] != 0 && b.v[2] != 0,
               a.v[3] != 0 && b.v[3] != 0);
}
inline Scalar4 operator-(const Scalar4& a) { return Scalar4::of(-a.v[0], -a.v[1], -a.v[2], -a.v[3]); }
inline Scalar4 sqrt(const Scalar4& a) {
  return Scalar4::of(std::sqrt(a.v[0]), std::sqrt(a.v[1]), std::sqrt(a.v[2]), std::sqrt(a.v[3]));
}
inline Scalar4 fabs(const Scalar4& a) {
  return Scalar4::of(std::fabs(a.v[0]), std::fabs(a.v[1]), std::fabs(a.v[2]), std::fabs(a.v[3]));
}
inline unsigned bits(const Scalar4& mask) {
  unsigned b = 0;
  for (int l = 0; l < 4; ++l) b |= (mask.v[l] != 0 ? 1u : 0u) << l;
  return b;
}

}  // namespace fj::simd
