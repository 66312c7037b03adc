// Order-independent sums of per-atom forces and torques: plain C++, no LIGGGHTS types.
//
// Floating-point addition is not associative, so the force on a sphere summed over its
// contacts depends on the order in which the neighbour list visits them, and that order
// changes with the number of MPI ranks, with every neighbour-list build and across a
// restart. Once a bond is close to failure, that last-bit difference decides which element
// fails first and the runs part. Here every contribution is split, by a deterministic
// function of its value alone, into a coarse part (a multiple of 2^45 units) and a fine part
// (a whole number of units, |fine| <= 2^44); each part is summed in its own double, where every
// partial sum is a multiple of its quantum below 2^53 quanta and so exact: the sums, hence
// the forces, do not depend on the order. They are rounded to one double once per step.
//
// Unit: 2^(e - 80) for a reference magnitude 2^e (~1e-24 of it: a contribution above 1e-8 of
// the reference keeps all its 53 bits). Exact while one contribution stays below 2^95 units
// (~3e4 x the reference), a sphere's coarse sum below 2^98 units and it has fewer than 256
// contributions; beyond, sums are still formed but may round (add() reports values it cannot
// take: not finite or above the range).
#pragma once

#ifdef __FAST_MATH__
#error "exact_sum.h needs strict IEEE arithmetic: its rounding steps do not survive -ffast-math"
#endif

#include <cmath>
#include <vector>

namespace fj {

class ExactSum {
public:
  static constexpr int kComponents = 6;  // force x, y, z, torque x, y, z
  static constexpr int kBelow = 80;      // unit = 2^(exponent of the reference - kBelow)
  static constexpr int kCoarse = 45;     // coarse quantum: 2^kCoarse units
  static constexpr int kRange = 95;      // largest contribution: 2^kRange units

  // reference magnitudes of a force and of a torque (e.g. E* R^2 and E* R^3)
  void set_scales(double force_ref, double torque_ref) {
    set_unit(force_ref, 0);
    set_unit(torque_ref, 1);
  }
  // room for n atoms; sums not yet taken are kept (take() leaves every sum at zero)
  void reserve(int n) {
    if (static_cast<size_t>(n) * 2 * kComponents > acc_.size()) acc_.resize(static_cast<size_t>(n) * 2 * kComponents, 0.0);
  }
  int size() const { return static_cast<int>(acc_.size() / (2 * kComponents)); }

  // adds force f and torque t to atom a; false (nothing added) if a value is not finite or
  // beyond the range
  bool add(int a, const double* f, const double* t) {
    double v[kComponents];
    if (!scaled(f, t, v)) return false;
    accumulate(a, v);
    return true;
  }
  // adds f, ta to atom a and -f, tb to atom b (a bond: equal and opposite forces), splitting f once
  bool add_pair(int a, int b, const double* f, const double* ta, const double* tb) {
    double va[kComponents], vb[kComponents];
    if (!scaled(f, ta, va)) return false;
    for (int c = 0; c < 3; ++c) vb[3 + c] = tb[c] * inv_unit_[1];  // (f's part is va's)
    for (int c = 3; c < kComponents; ++c)
      if (!(std::fabs(vb[c]) < kLimit)) return false;
    double* acc_a = at(a);
    double* acc_b = at(b);
    for (int c = 0; c < 3; ++c) {  // the split is odd: the parts of -x are minus those of x
      double coarse, fine;
      split(va[c], coarse, fine);
      acc_a[c] += coarse;
      acc_a[kComponents + c] += fine;
      acc_b[c] -= coarse;
      acc_b[kComponents + c] -= fine;
    }
    for (int c = 3; c < kComponents; ++c) {
      double coarse, fine;
      split(va[c], coarse, fine);
      acc_a[c] += coarse;
      acc_a[kComponents + c] += fine;
      split(vb[c], coarse, fine);
      acc_b[c] += coarse;
      acc_b[kComponents + c] += fine;
    }
    return true;
  }
  void prefetch(int a) const {
    if (static_cast<size_t>(a + 1) * 2 * kComponents > acc_.size()) return;
    __builtin_prefetch(&acc_[static_cast<size_t>(a) * 2 * kComponents], 1);
    __builtin_prefetch(&acc_[static_cast<size_t>(a) * 2 * kComponents + 8], 1);
  }
  // the sums of atom a as doubles (one rounding each), which start again from zero
  void take(int a, double* f, double* t) {
    double* acc = at(a);
    for (int c = 0; c < 3; ++c) {
      f[c] = (acc[c] + acc[kComponents + c]) * unit_[0];
      t[c] = (acc[3 + c] + acc[kComponents + 3 + c]) * unit_[1];
    }
    for (int c = 0; c < 2 * kComponents; ++c) acc[c] = 0.0;
  }

private:
  // adding and subtracting 1.5 x 2^(52 + k) rounds a double below 2^(51 + k) to a multiple of
  // 2^k (round to nearest even: a function of the value alone; needs strict IEEE arithmetic)
  static constexpr double kCoarseMagic = 1.5 * 4503599627370496.0 * 35184372088832.0;  // 1.5 2^52 2^45
  static constexpr double kUnitMagic = 1.5 * 4503599627370496.0;                       // 1.5 2^52
  static constexpr double kLimit = 39614081257132168796771975168.0;                    // 2^95

  double* at(int a) { return &acc_[static_cast<size_t>(a) * 2 * kComponents]; }
  // v in units; false for a value that is not finite or beyond the range
  bool scaled(const double* f, const double* t, double* v) const {
    for (int c = 0; c < 3; ++c) {
      v[c] = f[c] * inv_unit_[0];  // exact: a power of two
      v[3 + c] = t[c] * inv_unit_[1];
    }
    bool ok = true;
    for (int c = 0; c < kComponents; ++c) ok &= std::fabs(v[c]) < kLimit;  // false for NaN too
    return ok;
  }
  // coarse: the nearest multiple of 2^45 units; fine: the exact rest, rounded to whole units
  static void split(double v, double& coarse, double& fine) {
    coarse = (v + kCoarseMagic) - kCoarseMagic;
    fine = ((v - coarse) + kUnitMagic) - kUnitMagic;
  }
  void accumulate(int a, const double* v) {
    double* acc = at(a);
    for (int c = 0; c < kComponents; ++c) {
      double coarse, fine;
      split(v[c], coarse, fine);
      acc[c] += coarse;
      acc[kComponents + c] += fine;
    }
  }

  void set_unit(double ref, int k) {
    int e = 0;
    std::frexp(ref > 0 && std::isfinite(ref) ? ref : 1.0, &e);
    unit_[k] = std::ldexp(1.0, e - kBelow);
    inv_unit_[k] = std::ldexp(1.0, kBelow - e);
  }

  double unit_[2] = {1, 1}, inv_unit_[2] = {1, 1};
  std::vector<double> acc_;  // per atom: 6 coarse sums, then 6 fine sums
};

}  // namespace fj
