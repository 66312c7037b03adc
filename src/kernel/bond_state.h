// A bond's state: the slot table of one bond, and BondView, the named accessors every user of
// it goes through (kernel, adapter, computes, tests).
//
// A state is two blocks: the core (slots kFlag..kDistPrev, kCore doubles, what every bond
// needs) and the element block, what a bond needs only once an element is damaged (while intact
// the shear forces follow from the slip and the twist): the element shear forces (2 per element)
// and, in a deck with softening elements (flatjointFractureEnergy), the shear force of each
// element's damaged part (2 per element) and its damage D (1 per element). Stored contiguously
// (BondView(h): the core then the block) or apart (BondView(core, block): the add-on's bond
// table, bond_store.h, gives a damaged bond a block and an intact one none).
//
// An element's state is in the two masks: bonded (neither bit), softening (both bits: 0 < D < 1),
// separated in tension (tension bit alone) or in shear (shear bit alone).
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
  kMaskTension = 11,  // bit e alone: element e separated in tension (with kMaskShear's: softening)
  kMaskShear = 12,    // bit e alone: element e separated in shear (with kMaskTension's: softening)
  kStepFirst = 13,    // time step of the first damage of an element, softening or separation (-1: none)
  kStepLast = 14,     // time step of the last one (-1: none)
  kTensile = 15,      // local tensile strength t of this bond [Pa]
  kCohesion = 16,     // local cohesion c of this bond [Pa]
  kSlip = 17,         // intact bond: accumulated tangential displacement U in (t1,t2) [m] (2 slots)
  kDistPrev = 19,     // centre distance at the last update [m] (with kNormal: x2 - x1 then)
  kCore = 20,         // doubles of the core block
  kShear = 20,        // contiguous form: once an element is damaged, the element block: shear forces on
                      // body 2 in (t1,t2) [N] (2 per element; while intact they follow from kSlip and the
                      // twist), then with softening the damaged parts' shear forces [N] (2 per element)
                      // and the damage D of each element [-]
  kSize = kShear + 5 * Layout::kMaxElements  // contiguous form at the element cap, with softening
};
}  // namespace slot

// Doubles of an element block: 2 per element (shear forces), 5 with softening (and the damaged parts).
inline int block_size(const Layout& l, bool softening) { return (softening ? 5 : 2) * l.size(); }
// Doubles of a contiguous state with this layout (<= slot::kSize when the layout fits).
inline int history_size(const Layout& l, bool softening = false) { return slot::kShear + block_size(l, softening); }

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
  // The contiguous form (history_size(l, softening) doubles) of this state.
  void copy_to(double* out, const Layout& l, bool softening = false) const {
    for (int k = 0; k < slot::kCore; ++k) out[k] = h_[k];
    for (int k = 0; k < block_size(l, softening); ++k) out[slot::kShear + k] = s_[k];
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
  std::uint32_t softening_mask() const { return tension_mask() & shear_mask(); }
  double step_first_failure() const { return h_[slot::kStepFirst]; }  // -1: none
  double step_last_failure() const { return h_[slot::kStepLast]; }
  const double* element_shears() const { return s_; }  // 2 per element, (t1, t2)
  // softening elements (n: the layout's elements): the damaged part's shear force (t1, t2) and D
  const double* damaged_shears(int n) const { return s_ + 2 * n; }
  double damage(int e, int n) const { return s_[4 * n + e]; }
  int failed_tension() const { return __builtin_popcount(tension_mask() & ~shear_mask()); }  // separated
  int failed_shear() const { return __builtin_popcount(shear_mask() & ~tension_mask()); }
  int softening() const { return __builtin_popcount(softening_mask()); }
  int bonded_elements(const Layout& l) const {  // undamaged
    return l.size() - __builtin_popcount(tension_mask() | shear_mask());
  }
  int separated_elements() const { return failed_tension() + failed_shear(); }
  // 0 intact (no element damaged), 1 partly damaged, 2 broken (every element separated)
  int damage_state(const Layout& l) const {
    return intact() ? 0 : (separated_elements() == l.size() ? 2 : 1);
  }
  // the elements' damage, area-weighted: softening ones their D, separated ones 1
  double mean_damage(const Layout& l) const {
    double d = 0, a = 0;
    const std::uint32_t mt = tension_mask(), ms = shear_mask();
    for (int e = 0; e < l.size(); ++e) {
      const std::uint32_t bit = 1u << e;
      a += l[e].area;
      if ((mt & ms) & bit) d += l[e].area * damage(e, l.size());
      else if ((mt | ms) & bit) d += l[e].area;
    }
    return d / a;
  }

  // ---- write (BondView only)
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void clear(const Layout& l) const {  // (the core and the shear forces; nothing reads the rest while intact)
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
  // the softening part of the block: the damaged parts' shear forces (2 per element), then D per element
  template <bool W = kWritable, class = std::enable_if_t<W>>
  void set_softening(const double* damaged_shears_then_damage, int n_elements) const {
    for (int k = 0; k < 3 * n_elements; ++k) s_[2 * n_elements + k] = damaged_shears_then_damage[k];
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
