// Avx2x4: the four lanes of simd/lanes.h in one AVX register. Include it only inside a
// `#pragma GCC target("avx2")` region (flatjoint_batch.cpp), so that these functions, and the law
// templates instantiated on them there, are compiled for avx2 alone; a processor without AVX2 never
// calls them (flatjoint_batch.cpp chooses at run time). avx2, not fma: the same roundings.
#pragma once

#include <immintrin.h>

// (GCC does not inline these small functions across the target region on its own: force it)
#define FJ_AVX2 inline __attribute__((always_inline))

namespace fj::simd {

struct Avx2x4 {
  __m256d v;
  Avx2x4() = default;
  FJ_AVX2 Avx2x4(__m256d x) : v(x) {}          // NOLINT
  FJ_AVX2 Avx2x4(double x) : v(_mm256_set1_pd(x)) {}  // NOLINT: broadcast, as for doubles
  static FJ_AVX2 Avx2x4 of(double a, double b, double c, double d) { return _mm256_set_pd(d, c, b, a); }
};
FJ_AVX2 double lane(const Avx2x4& a, int l) {
  alignas(32) double t[4];
  _mm256_store_pd(t, a.v);
  return t[l];
}
FJ_AVX2 Avx2x4 operator+(const Avx2x4& a, const Avx2x4& b) { return _mm256_add_pd(a.v, b.v); }
FJ_AVX2 Avx2x4 operator-(const Avx2x4& a, const Avx2x4& b) { return _mm256_sub_pd(a.v, b.v); }
FJ_AVX2 Avx2x4 operator*(const Avx2x4& a, const Avx2x4& b) { return _mm256_mul_pd(a.v, b.v); }
FJ_AVX2 Avx2x4 operator/(const Avx2x4& a, const Avx2x4& b) { return _mm256_div_pd(a.v, b.v); }
FJ_AVX2 Avx2x4 operator&(const Avx2x4& a, const Avx2x4& b) { return _mm256_and_pd(a.v, b.v); }
FJ_AVX2 Avx2x4 operator<(const Avx2x4& a, const Avx2x4& b) { return _mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ); }  // NaN: false
FJ_AVX2 Avx2x4 operator>(const Avx2x4& a, const Avx2x4& b) { return _mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ); }
FJ_AVX2 Avx2x4 operator-(const Avx2x4& a) { return _mm256_xor_pd(a.v, _mm256_set1_pd(-0.0)); }
FJ_AVX2 Avx2x4 sqrt(const Avx2x4& a) { return _mm256_sqrt_pd(a.v); }
FJ_AVX2 Avx2x4 fabs(const Avx2x4& a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v); }
FJ_AVX2 unsigned bits(const Avx2x4& mask) { return static_cast<unsigned>(_mm256_movemask_pd(mask.v)); }

}  // namespace fj::simd

#undef FJ_AVX2
