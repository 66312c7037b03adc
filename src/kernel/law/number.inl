// The number types the law's templates are written on (no include guard: included inside a
// namespace by law/number.h, and again inside the avx2 region of flatjoint_batch.cpp).
//   T = double: one bond, 3-vectors are Eigen's Vec3;
//   T = a lane type of simd/lanes.h: several bonds side by side, 3-vectors are Lanes3<T>.
// Where the law branches (a half turn, a large turn per step), one bond takes the branch as it
// comes; lanes keep to the common branch and mark the lanes that would not in a Gate, so that the
// batch leaves them to the one-bond code (kOneBond<T> tells the two apart).
// FJ_LAW_INLINE (set by the includer) is the functions' inline hint: `inline` for one bond, whose
// step wants them inlined; empty for the lanes, whose step spills registers when it is one function.

using std::fabs;
using std::sqrt;

template <class T>
constexpr bool kOneBond = std::is_same<T, double>::value;

// three lane values, with Eigen's arithmetic order per component (free templates, not friends:
// GCC compiles a friend defined in a class template outside the avx2 region)
template <class T>
struct Lanes3 {
  T x_, y_, z_;
  Lanes3() = default;
  Lanes3(const T& a, const T& b, const T& c) : x_(a), y_(b), z_(c) {}
  const T& x() const { return x_; }
  const T& y() const { return y_; }
  const T& z() const { return z_; }
};
template <class T>
FJ_LAW_INLINE Lanes3<T> operator+(const Lanes3<T>& a, const Lanes3<T>& b) {
  return {a.x() + b.x(), a.y() + b.y(), a.z() + b.z()};
}
template <class T>
FJ_LAW_INLINE Lanes3<T> operator-(const Lanes3<T>& a, const Lanes3<T>& b) {
  return {a.x() - b.x(), a.y() - b.y(), a.z() - b.z()};
}
template <class T>
FJ_LAW_INLINE Lanes3<T> operator-(const Lanes3<T>& a) {
  return {-a.x(), -a.y(), -a.z()};
}
template <class T>
FJ_LAW_INLINE Lanes3<T> operator*(const Lanes3<T>& a, const T& s) {
  return {a.x() * s, a.y() * s, a.z() * s};
}
template <class T>
FJ_LAW_INLINE Lanes3<T> operator*(const T& s, const Lanes3<T>& a) {
  return {s * a.x(), s * a.y(), s * a.z()};
}
template <class T>
FJ_LAW_INLINE Lanes3<T> operator/(const Lanes3<T>& a, const T& s) {
  return {a.x() / s, a.y() / s, a.z() / s};
}

template <class T>
struct Vec3Of {
  using type = Lanes3<T>;
};
template <>
struct Vec3Of<double> {
  using type = Vec3;
};
template <class T>
using V3 = typename Vec3Of<T>::type;

// Eigen's Vector3d dot and squaredNorm, (x + y) + z; its cross (a1 b2 - a2 b1, a2 b0 - a0 b2, a0 b1 - a1 b0)
inline double dot(const Vec3& a, const Vec3& b) { return a.dot(b); }
inline double squared(const Vec3& a) { return a.squaredNorm(); }
inline Vec3 cross(const Vec3& a, const Vec3& b) { return a.cross(b); }
template <class T>
FJ_LAW_INLINE T dot(const Lanes3<T>& a, const Lanes3<T>& b) {
  return a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}
template <class T>
FJ_LAW_INLINE T squared(const Lanes3<T>& a) {
  return a.x() * a.x() + a.y() * a.y() + a.z() * a.z();
}
template <class T>
FJ_LAW_INLINE Lanes3<T> cross(const Lanes3<T>& a, const Lanes3<T>& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x()};
}

// The lanes that took the common branch at every branch point so far (bit l: lane l).
struct Gate {
  unsigned ok = ~0u;
  template <class M>
  void require(const M& mask) {
    ok &= bits(mask);
  }
};
