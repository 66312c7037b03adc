// advance_intact(): kBatch intact bonds advanced side by side, bit for bit as advance() would.
//
// A bond's step is a chain of dependent latencies (square roots, divisions, the frame's turn),
// so one bond at a time leaves most of the core idle. Here every operation of the kinematics
// (law/kinematics.h), the intact screen and sums (law/intact.h), the assembly and the commit is
// applied to kBatch lanes at once, each lane the same IEEE operation in the same order as the
// scalar code (Eigen's fixed-size sums run left to right), so the results are identical to the
// last bit (tests/kernel/test_batch.cpp) while the lanes' chains overlap. Lanes the scalar code
// would take down another branch (an element may fail, a turn of more than 1e-3 rad per step, a
// half turn of the normal) are left for advance(): nothing of theirs is written.
//
// This header is the implementation, included by flatjoint_batch.cpp once per instruction set,
// each time in a namespace of its own (FJ_LANES_NS): SSE2 lanes (every x86-64; plain arrays
// elsewhere) and, on x86-64, AVX2 lanes (FJ_LANES_AVX: every function of it compiled for the
// avx2 target, not fma: no fused multiply-adds, so the same roundings), chosen at run time.
#include <algorithm>
#include <cmath>

#include "flatjoint.h"
#include "law/thermal.h"

#if defined(FJ_LANES_AVX)
#include <immintrin.h>
#define FJ_TARGET __attribute__((target("avx2"), always_inline))
#else
#if defined(__SSE2__) && !defined(FJ_NO_SIMD)
#define FJ_LANES_SSE2 1
#include <emmintrin.h>
#endif
#define FJ_TARGET
#endif

namespace fj {

namespace FJ_LANES_NS {

constexpr int L = kBatch;
static_assert(L == 4, "the lane type holds 4 values");

// One value per lane, and lane masks (all bits set: true). AVX holds the four lanes in one
// register, SSE2 (every x86-64) a lane pair per register; elsewhere plain arrays. Every
// operation is the scalar IEEE one per lane.
#if defined(FJ_LANES_AVX)
struct D {
  __m256d v;
};
FJ_TARGET inline D make(double a, double b, double c, double d) { return {_mm256_set_pd(d, c, b, a)}; }
FJ_TARGET inline D splat(double x) { return {_mm256_set1_pd(x)}; }
FJ_TARGET inline double lane(const D& a, int l) {
  alignas(32) double t[4];
  _mm256_store_pd(t, a.v);
  return t[l];
}
FJ_TARGET inline D operator+(const D& a, const D& b) { return {_mm256_add_pd(a.v, b.v)}; }
FJ_TARGET inline D operator-(const D& a, const D& b) { return {_mm256_sub_pd(a.v, b.v)}; }
FJ_TARGET inline D operator*(const D& a, const D& b) { return {_mm256_mul_pd(a.v, b.v)}; }
FJ_TARGET inline D operator/(const D& a, const D& b) { return {_mm256_div_pd(a.v, b.v)}; }
FJ_TARGET inline D operator&(const D& a, const D& b) { return {_mm256_and_pd(a.v, b.v)}; }
FJ_TARGET inline D operator<(const D& a, const D& b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }  // NaN: false
FJ_TARGET inline D operator>(const D& a, const D& b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
FJ_TARGET inline D operator-(const D& a) { return {_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))}; }
FJ_TARGET inline D vsqrt(const D& a) { return {_mm256_sqrt_pd(a.v)}; }
FJ_TARGET inline D vabs(const D& a) { return {_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v)}; }
FJ_TARGET inline unsigned bits(const D& mask) { return static_cast<unsigned>(_mm256_movemask_pd(mask.v)); }
#elif defined(FJ_LANES_SSE2)
struct D {
  __m128d lo, hi;
};
FJ_TARGET inline D make(double a, double b, double c, double d) { return {_mm_set_pd(b, a), _mm_set_pd(d, c)}; }
FJ_TARGET inline D splat(double v) { return {_mm_set1_pd(v), _mm_set1_pd(v)}; }
FJ_TARGET inline double lane(const D& a, int l) {
  const __m128d h = l < 2 ? a.lo : a.hi;
  return _mm_cvtsd_f64((l & 1) ? _mm_unpackhi_pd(h, h) : h);
}
#define FJ_LANE_OP(op, fn) \
  inline D operator op(const D& a, const D& b) { return {fn(a.lo, b.lo), fn(a.hi, b.hi)}; }
FJ_LANE_OP(+, _mm_add_pd)
FJ_LANE_OP(-, _mm_sub_pd)
FJ_LANE_OP(*, _mm_mul_pd)
FJ_LANE_OP(/, _mm_div_pd)
FJ_LANE_OP(&, _mm_and_pd)
FJ_LANE_OP(<, _mm_cmplt_pd)
FJ_LANE_OP(>, _mm_cmpgt_pd)
#undef FJ_LANE_OP
FJ_TARGET inline D operator-(const D& a) { return {_mm_xor_pd(a.lo, _mm_set1_pd(-0.0)), _mm_xor_pd(a.hi, _mm_set1_pd(-0.0))}; }
FJ_TARGET inline D vsqrt(const D& a) { return {_mm_sqrt_pd(a.lo), _mm_sqrt_pd(a.hi)}; }
FJ_TARGET inline D vabs(const D& a) { return {_mm_andnot_pd(_mm_set1_pd(-0.0), a.lo), _mm_andnot_pd(_mm_set1_pd(-0.0), a.hi)}; }
FJ_TARGET inline unsigned bits(const D& mask) {
  return static_cast<unsigned>(_mm_movemask_pd(mask.lo) | (_mm_movemask_pd(mask.hi) << 2));
}
#else
struct D {
  double v[L];
};
FJ_TARGET inline D make(double a, double b, double c, double d) { return {{a, b, c, d}}; }
FJ_TARGET inline D splat(double x) { return {{x, x, x, x}}; }
FJ_TARGET inline double lane(const D& a, int l) { return a.v[l]; }
#define FJ_LANE_OP(op) \
  inline D operator op(const D& a, const D& b) {          \
    D r;                                                  \
    for (int l = 0; l < L; ++l) r.v[l] = a.v[l] op b.v[l]; \
    return r;                                             \
  }
FJ_LANE_OP(+)
FJ_LANE_OP(-)
FJ_LANE_OP(*)
FJ_LANE_OP(/)
#undef FJ_LANE_OP
FJ_TARGET inline D mask_of(bool a, bool b, bool c, bool d) { return {{a ? 1.0 : 0.0, b ? 1.0 : 0.0, c ? 1.0 : 0.0, d ? 1.0 : 0.0}}; }
FJ_TARGET inline D operator<(const D& a, const D& b) { return mask_of(a.v[0] < b.v[0], a.v[1] < b.v[1], a.v[2] < b.v[2], a.v[3] < b.v[3]); }
FJ_TARGET inline D operator>(const D& a, const D& b) { return b < a; }
FJ_TARGET inline D operator&(const D& a, const D& b) {
  return mask_of(a.v[0] != 0 && b.v[0] != 0, a.v[1] != 0 && b.v[1] != 0, a.v[2] != 0 && b.v[2] != 0,
                 a.v[3] != 0 && b.v[3] != 0);
}
FJ_TARGET inline D operator-(const D& a) { return {{-a.v[0], -a.v[1], -a.v[2], -a.v[3]}}; }
FJ_TARGET inline D vsqrt(const D& a) { return {{std::sqrt(a.v[0]), std::sqrt(a.v[1]), std::sqrt(a.v[2]), std::sqrt(a.v[3])}}; }
FJ_TARGET inline D vabs(const D& a) { return {{std::fabs(a.v[0]), std::fabs(a.v[1]), std::fabs(a.v[2]), std::fabs(a.v[3])}}; }
FJ_TARGET inline unsigned bits(const D& mask) {
  unsigned b = 0;
  for (int l = 0; l < L; ++l) b |= (mask.v[l] != 0 ? 1u : 0u) << l;
  return b;
}
#endif
FJ_TARGET inline D operator+(const D& a, double s) { return a + splat(s); }
FJ_TARGET inline D operator+(double s, const D& a) { return splat(s) + a; }
FJ_TARGET inline D operator-(const D& a, double s) { return a - splat(s); }
FJ_TARGET inline D operator-(double s, const D& a) { return splat(s) - a; }
FJ_TARGET inline D operator*(const D& a, double s) { return a * splat(s); }
FJ_TARGET inline D operator*(double s, const D& a) { return splat(s) * a; }
FJ_TARGET inline D operator/(const D& a, double s) { return a / splat(s); }
FJ_TARGET inline D operator<(const D& a, double s) { return a < splat(s); }
FJ_TARGET inline D operator>(const D& a, double s) { return a > splat(s); }

struct D3 {
  D x, y, z;
};

FJ_TARGET inline D3 operator+(const D3& a, const D3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
FJ_TARGET inline D3 operator-(const D3& a, const D3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
FJ_TARGET inline D3 operator-(const D3& a) { return {-a.x, -a.y, -a.z}; }
FJ_TARGET inline D3 operator*(const D3& a, D s) { return {a.x * s, a.y * s, a.z * s}; }
FJ_TARGET inline D3 operator*(D s, const D3& a) { return {s * a.x, s * a.y, s * a.z}; }
FJ_TARGET inline D3 operator*(double s, const D3& a) { return splat(s) * a; }
FJ_TARGET inline D3 operator/(const D3& a, D s) { return {a.x / s, a.y / s, a.z / s}; }
// Eigen's Vector3d dot and squaredNorm: (x + y) + z
FJ_TARGET inline D dot(const D3& a, const D3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
FJ_TARGET inline D squared(const D3& a) { return a.x * a.x + a.y * a.y + a.z * a.z; }
// Eigen's cross: (a1 b2 - a2 b1, a2 b0 - a0 b2, a0 b1 - a1 b0)
FJ_TARGET inline D3 cross(const D3& a, const D3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// the lanes of a vector per lane
template <class F>
FJ_TARGET inline D3 gather3(F f) {
  const Vec3 a = f(0), b = f(1), c = f(2), d = f(3);
  return {make(a.x(), b.x(), c.x(), d.x()), make(a.y(), b.y(), c.y(), d.y()), make(a.z(), b.z(), c.z(), d.z())};
}
template <class F>
FJ_TARGET inline D gather(F f) {
  return make(f(0), f(1), f(2), f(3));
}
FJ_TARGET inline Vec3 get(const D3& v, int l) { return Vec3(lane(v.x, l), lane(v.y, l), lane(v.z, l)); }

struct Frame3 {
  D3 t1, t2, n;
};

// law::reorthonormal
FJ_TARGET inline Frame3 reorthonormal(const D3& t1_turned, const D3& n) {
  Frame3 f;
  f.n = n;
  const D3 t = t1_turned - dot(t1_turned, n) * n;
  f.t1 = t * (1.5 - 0.5 * squared(t));
  f.t2 = cross(n, f.t1);
  return f;
}

#if defined(FJ_LANES_AVX)
__attribute__((target("avx2")))
#endif
unsigned advance_lanes(const BondView* b, const Pair* p, const BondParams* bp, int n, const Layout& layout,
                       double dt, Result* r) {
  if (n <= 0) return 0;
  // ---- gather (lanes beyond n repeat lane 0; their results are dropped)
  auto k = [n](int l) { return l < n ? l : 0; };
  const D3 x1 = gather3([&](int l) { return p[k(l)].x1; });
  const D3 x2 = gather3([&](int l) { return p[k(l)].x2; });
  const D3 w1 = gather3([&](int l) { return p[k(l)].w1; });
  const D3 w2 = gather3([&](int l) { return p[k(l)].w2; });
  const D3 n_old = gather3([&](int l) { return b[k(l)].normal(); });
  const D3 t1_old = gather3([&](int l) { return b[k(l)].t1(); });
  const D3 theta_old = gather3([&](int l) { return b[k(l)].theta(); });
  const D r1 = gather([&](int l) { return p[k(l)].r1; });
  const D r2 = gather([&](int l) { return p[k(l)].r2; });
  const D rest = gather([&](int l) { return law::rest_length(b[k(l)].reference_rest_length(), p[k(l)]); });
  const D dist_prev = gather([&](int l) { return b[k(l)].last_distance(); });
  const D slip_x = gather([&](int l) { return b[k(l)].slip().x(); });
  const D slip_y = gather([&](int l) { return b[k(l)].slip().y(); });
  const D kn = gather([&](int l) { return bp[k(l)].kn; });
  const D ks = gather([&](int l) { return bp[k(l)].ks; });
  const D rb = gather([&](int l) { return bp[k(l)].rb; });
  const D tan_phi = gather([&](int l) { return bp[k(l)].tan_phi; });
  const D tensile = gather([&](int l) { return b[k(l)].tensile_strength(); });
  const D cohesion = gather([&](int l) { return b[k(l)].cohesion(); });
  unsigned eligible = 0;
  for (int l = 0; l < n; ++l) eligible |= (b[l].intact() ? 1u : 0u) << l;

  // ---- kinematics (law::kinematics, advance = true)
  const D3 d = x2 - x1;
  const D dist = vsqrt(squared(d));
  const D3 nn = d / dist;
  // rotate_between(t1_old, n_old, nn): Rodrigues' formula
  const D3 kx = cross(n_old, nn);
  const D c = dot(n_old, nn);
  eligible &= bits(c > -1.0 + 1e-12);
  D3 t1 = (t1_old * c + cross(kx, t1_old)) + kx * (dot(kx, t1_old) / (1.0 + c));
  // spin about the mid-step normal
  const D3 n_mid = 0.5 * (n_old + nn);
  const D dphi = 0.5 * dot(w1 + w2, n_mid) * dt;
  const D p2 = dphi * dphi;
  eligible &= bits(vabs(dphi) < 1e-3);
  const D cs = 1.0 - 0.5 * p2 + p2 * p2 / 24.0;
  const D sn = dphi * (1.0 - p2 / 6.0 + p2 * p2 / 120.0);
  t1 = t1 * cs + cross(nn, t1) * sn;
  const Frame3 f = reorthonormal(t1, nn);
  const D c1 = 0.5 * (dist + r1 - r2);
  const D c2 = dist - c1;
  const D gap = dist - r1 - r2;
  const D dn = dist - rest;
  const D f1 = 1.0 + squared(w1) * dt * dt / 12.0;
  const D f2 = 1.0 + squared(w2) * dt * dt / 12.0;
  const D3 d_step = d - dist_prev * n_old;
  const D dist_mid = 0.5 * (dist + dist_prev);
  const D c1_mid = 0.5 * (dist_mid + r1 - r2), c2_mid = dist_mid - c1_mid;
  const D3 slip = d_step - splat(dt) * cross((c2_mid * f2) * w2 + (c1_mid * f1) * w1, n_mid);
  const D3 dw = (w2 - w1) * splat(dt);
  const D moved = vsqrt(squared(slip));
  const D turned = vsqrt(squared(dw));
  // law::mid_frame(t1_old, n_old, f)
  D3 nm = splat(0.5) * (n_old + f.n);
  nm = nm * (1.5 - 0.5 * squared(nm));
  const Frame3 m = reorthonormal(splat(0.5) * (t1_old + f.t1), nm);
  const D du_x = dot(slip, m.t1), du_y = dot(slip, m.t2);
  const D dtwist = dot(dw, m.n);
  const D3 theta = theta_old + D3{dot(dw, m.t1), dot(dw, m.t2), dtwist};

  // ---- the intact screen (law::intact_state)
  const D ux = slip_x + du_x, uy = slip_y + du_y;
  const D bx = -theta.y * rb, by = theta.x * rb, tw = theta.z * rb;
  const double cmax = layout.max_centroid_radius();
  const D sigma_max = kn * (dn + vsqrt(bx * bx + by * by) * cmax);
  const D tau_max = ks * (vsqrt(ux * ux + uy * uy) + vabs(tw) * cmax);
  eligible &= bits(sigma_max < tensile) & bits(tau_max < cohesion - sigma_max * tan_phi);

  // ---- the sums (law::intact_sums) and the forces (assemble)
  const double sx = layout.first_moment().x(), sy = layout.first_moment().y(), a = layout.area();
  const double ixx = layout.ixx(), ixy = layout.ixy(), iyy = layout.iyy(), polar = layout.lumped_polar_moment();
  const D rb2 = rb * rb;
  const D fn = kn * rb2 * (a * dn + bx * sx + by * sy);
  const D qx = kn * rb2 * rb * (dn * sx + ixx * bx + ixy * by);
  const D qy = kn * rb2 * rb * (dn * sy + ixy * bx + iyy * by);
  const D fsx = -ks * rb2 * (a * ux - tw * sy);
  const D fsy = -ks * rb2 * (a * uy + tw * sx);
  const D twist = -ks * rb2 * rb * (sx * uy - sy * ux + tw * polar);
  const D3 force2 = (-fn * f.n + fsx * f.t1) + fsy * f.t2;
  const D3 moment2 = (-qy * f.t1 + qx * f.t2) + twist * f.n;
  const D3 torque2 = moment2 + cross(-c2 * f.n, force2);
  const D3 force1 = -force2;
  const D3 torque1 = -moment2 + cross(c1 * f.n, force1);
  const D motion = moved + rb * turned;

  // ---- scatter and commit (fj::commit: frame, theta, distance, slip) the eligible lanes
  const unsigned done = eligible;
  for (int l = 0; l < n; ++l) {
    if (!((eligible >> l) & 1u)) continue;
    Result& o = r[l];
    o = Result();
    o.force1 = get(force1, l);
    o.force2 = get(force2, l);
    o.torque1 = get(torque1, l);
    o.torque2 = get(torque2, l);
    o.moment2 = get(moment2, l);
    o.normal_force = lane(fn, l);
    o.gap = lane(gap, l);
    o.motion = lane(motion, l);
    b[l].set_frame(get(f.t1, l), get(f.n, l), get(theta, l), lane(dist, l));
    b[l].set_slip(lane(ux, l), lane(uy, l));
  }
  return done;
}

}  // namespace FJ_LANES_NS

}  // namespace fj

#undef FJ_TARGET
