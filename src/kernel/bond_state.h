// A bond's state: the slot table of one bond, and BondView, the named accessors every user of
// it goes through (kernel, adapter, computes, tests).
//
// A state is two blocks: the core (slots kFlag..kDistPrev, kCore doubles, what every bond
// needs) and the element shear forces (2 per element, what a bond needs only once an element
// has failed: while intact they follow from the slip and the twist). Stored contiguously
// (BondView(h): the core then the shears) or apart (BondView(core, shears): the add-on's bond
// table, bond_store.h, gives a damaged bond a shear block and an intact one none).
//
// All slots are stored in the canonical orientation (body 1 = lower atom tag), so none flips
// sign when the pair is seen from the other atom.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "layout.h"

namespace fj {

namespace slot {
enum : int {
  kFlag = 0,          // 0 never bonded, 1 bonded (installed)
  kD0 = 1,            // rest length at the reference temperature: the centre distance at
                      // installation, less the thermal strains then (law/thermal.h) [m]
  kT1 = 2,            // interface frame first axis t1 (global, 3 slots)
  kNormal = 5,        // normal at the last update (global, 3 slots)
  kTheta = 8,         // relative rotation of body 2 w.r.t. 1 in (t1,t2,n) [rad] (3 slots)
  kMaskTension = 11,  // bit e set: element e failed in tension
  kMaskShear = 12,    // bit e set: element e failed in shear
  kStepFirst = 13,    // time step of the first element failure (-1: none)
  kStepLast = 14,     // time step of the last element failure (-1: none)
  kTensile = 15,      // local tensile strength t of this bond [Pa]
  kCohesion = 16,     // local cohesion c of this bond [Pa]
  kSlip = 17,         // intact bond: accumulated tangential displacement U in (t1,t2) [m] (2 slots)
  kDistPrev = 19,     // centre distance at the last update [m] (with kNormal: x2 - x1 then)
  kCore = 20,         // doubles of the core block
  kShear = 20,        // contiguous form: once an element failed, element shear forces on body 2
                      // in (t1,t2) [N] (2 per element); while intact they follow from kSlip and the twist
  kSize = kShear + 2 * Layout::kMaxElements  // contiguous form at the element cap
};
}  // namespace slot

// Doubles of a contiguous state with this layout (<= slot::kSize when the layout fits).
inline int history_size(const Layout& l) { return slot::kShear + 2 * l.size(); }

// Named access to one bond's history. D = double (BondView) or const double (ConstBondView);
// the setters exist only for the former. Views are a pointer: pass them by value.
template <class D>
class BasicBondView {
  static constexpr bool kWritable = !std::is_const<D>::value;

public:
  explicit BasicBondView(D* h) : h_(h), s_(h + slot::kShear) {}  // contiguous: core, then shears
  BasicBondView(D* core, D* shears) : h_(core), s_(shears) {}
  template <class E, class = std::enable_if_t<std::is_convertible<E*, D*>::value>>
  BasicBondView(BasicBondView<E> other) : h_(other.core()), s_(other.shears()) {}  // BondView -> ConstBondView

  D* core() const { return h_; }
  D* shears() const { return s_; }
  // The contiguous form (history_size(l) doubles) of this state.
  void copy_to(double* out, const Layout& l) const {
    for (int k = 0; k < slot::kCore; ++k) out[k] = h_[k];
    for (int k = 0; k < 2 * l.size(); ++k) out[slot::kShear + k] = s_[k];
  }

  // ---- read
  bool bonded() const { return h_[slot::kFlag] == 1.0; }
  double reference_rest_length() const { return h_[slot::kD0]; }
  double last_distance() const { return h_[slot::kDistPrev]; }
  Vec3 t1() const { return vec3(slot::kT1); }
  Vec3 normal() const { return vec3(slot::kNormal); }
  Vec3 theta() const { return vec3(slot::kTheta); }
  Vec2 slip() const { return Vec2(h_[slot::kSlip], h_[slot::kSlip + 1]); }
  double tensile_strength() const { return h_[slot::kTensile]; }
  double cohesion() const { return h_[slot::kCohesion]; }
  std::uint32_t tension_mask() const { return static_cast<std::uint32_t>(h_[slot::kMaskTension]); }
  std::uint32_t shear_mask() const { return static_cast<std::uint32_t>(h_[slot::kMaskShear]); }
  bool intact() const { return (tension_mask() | shear_mask()) == 0; }
  double step_first_failure() const { return h_[slot::kStepFirst]; }  // -1: none
  double step_last_failure() const { return h_[slot::kStepLast]; }
  const double* element_shears() const { return s_; }  // 2 per element, (t1, t2)
  int failed_tension() const { return __builtin_popcount(tension_mask()); }
  int failed_shear() const { return __builtin_popcount(shear_mask()); }
  int bonded_elements(const Layout& l) const { return l.size() - failed_tension() - failed_shear(); }

  // ---- write (BondView only)
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void clear(const Layout& l) const {
    for (int k = 0; k < slot::kCore; ++k) h_[k] = 0.0;
    for (int k = 0; k < 2 * l.size(); ++k) s_[k] = 0.0;
  }
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void install(double rest_length, double distance, const Vec3& t1, const Vec3& n, double tensile,
               double cohesion) const {
    h_[slot::kFlag] = 1;
    h_[slot::kD0] = rest_length;
    h_[slot::kDistPrev] = distance;
    set_vec3(slot::kT1, t1);
    set_vec3(slot::kNormal, n);
    h_[slot::kStepFirst] = h_[slot::kStepLast] = -1;
    h_[slot::kTensile] = tensile;
    h_[slot::kCohesion] = cohesion;
  }
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void set_strengths(double tensile, double cohesion) const {
    h_[slot::kTensile] = tensile;
    h_[slot::kCohesion] = cohesion;
  }
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void forget() const { h_[slot::kFlag] = 0; }
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void set_frame(const Vec3& t1, const Vec3& n, const Vec3& theta, double distance) const {
    set_vec3(slot::kT1, t1);
    set_vec3(slot::kNormal, n);
    set_vec3(slot::kTheta, theta);
    h_[slot::kDistPrev] = distance;
  }
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void set_slip(double ux, double uy) const {
    h_[slot::kSlip] = ux;
    h_[slot::kSlip + 1] = uy;
  }
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void set_masks(std::uint32_t tension, std::uint32_t shear) const {
    h_[slot::kMaskTension] = static_cast<double>(tension);
    h_[slot::kMaskShear] = static_cast<double>(shear);
  }
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void record_failure(long step) const {
    if (h_[slot::kStepFirst] < 0) h_[slot::kStepFirst] = static_cast<double>(step);
    h_[slot::kStepLast] = static_cast<double>(step);
  }
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void set_element_shears(const double* fs, int n_elements) const {
    for (int k = 0; k < 2 * n_elements; ++k) s_[k] = fs[k];
  }
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void set_element_shear(int e, double fx, double fy) const {
    s_[2 * e] = fx;
    s_[2 * e + 1] = fy;
  }

private:
  Vec3 vec3(int s) const { return Vec3(h_[s], h_[s + 1], h_[s + 2]); }
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void set_vec3(int s, const Vec3& v) const {
    h_[s] = v[0];
    h_[s + 1] = v[1];
    h_[s + 2] = v[2];
  }
  D* h_;  // core
  D* s_;  // element shears
};

using BondView = BasicBondView<double>;
using ConstBondView = BasicBondView<const double>;

}  // namespace fj
