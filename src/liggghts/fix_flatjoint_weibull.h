// fix ID group flatjoint/weibull seed S m M sigma0 X [scatter tensile|cohesion|both]
//                                [pair I J m M sigma0 X] ...
// Weibull-distributed local strengths for cohesion flatjoint (seed D3.1, section 4.1): each
// bond's value is drawn once, when the bond is installed, from the seed and the two atom IDs
// only (docs/fix_flatjoint_weibull.md). The fix does nothing per step.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fix.h"
#include "weibull.h"

namespace fjl {

class FixFlatJointWeibull : public LAMMPS_NS::Fix {
public:
  enum Scatter { kTensile = 0, kCohesion = 1, kBoth = 2 };

  FixFlatJointWeibull(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  int setmask() override { return 0; }
  void init() override;

  // Strengths of a new bond: the deck's t and c for the type pair, scattered as configured.
  void draw(int itype, int jtype, long tag_a, long tag_b, double& tensile, double& cohesion) const;
  Scatter scatter() const { return scatter_; }
  const fj::WeibullLaw& law(int itype, int jtype) const;
  // Identifies the parameters (stored with installed bonds: a restart must not change them).
  double signature() const { return signature_; }
  std::string describe() const;

  // Statistics of the strengths drawn at installation, per type pair (owner copies only), and
  // their report beside the law's own mean and CoV (collective).
  void begin_installation();
  void record(int itype, int jtype, double tensile, double cohesion);
  void report_installation();

private:
  struct Drawn {
    double n = 0, sum = 0, sum2 = 0, min = 1e300, max = -1e300;
  };
  std::vector<Drawn> drawn_;  // (ntypes+1)^2, lower type first
  struct PairLaw {
    int i, j;
    fj::WeibullLaw law;
  };
  [[noreturn]] void fail(const std::string& what) const;
  fj::WeibullLaw parse_law(int narg, char** arg, int& iarg, const std::string& where) const;

  uint64_t seed_ = 0;
  Scatter scatter_ = kTensile;
  fj::WeibullLaw global_{0, 0};
  std::vector<PairLaw> pairs_;          // as given
  std::vector<fj::WeibullLaw> table_;   // (ntypes+1)^2 after init
  int ntypes_ = 0;
  double signature_ = 0;
};

}  // namespace fjl
