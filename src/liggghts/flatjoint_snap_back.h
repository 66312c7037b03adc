// The set-up check of softening elements (docs/cohesion_flatjoint.md, "Softening"): a bond whose
// centre distance L is at or beyond the largest L its softening law allows without snap-back
// (fj::law::largest_length) refuses the deck before the first step, on every rank, naming the
// type pair, L, the strengths, E* and the fracture energies of the worst such bond.
#pragma once

#include <map>

#include "flatjoint.h"
#include "lammps.h"

namespace fjl {

class SnapBackCheck {
public:
  void begin() { worst_ = Worst(); screens_.clear(); }  // a set-up pass starts
  // a bond of a softening type pair (bp.soft), in canonical order, with its drawn strengths
  void add(const fj::Pair& p, const fj::BondParams& bp, double tensile, double cohesion, int itype, int jtype);
  void finish(LAMMPS_NS::LAMMPS* lmp);  // collective: refuses when a bond is beyond its limit

private:
  // L_max is non-increasing in t and c (a larger envelope holds more strain energy at every onset):
  // per type pair, the limit at the largest t and c seen so far clears most bonds without a search
  struct Screen {
    double t = 0, c = 0, limit = 0;
  };
  struct Worst {
    double ratio = 0;  // L / L_max of the worst bond on this rank
    double l = 0, limit = 0, t = 0, c = 0;
    int itype = 0, jtype = 0;
    const fj::Material* m = nullptr;
  };
  std::map<const fj::Material*, Screen> screens_;
  Worst worst_;
};

}  // namespace fjl
