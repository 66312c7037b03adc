// The stable time step of the bonded assembly (PFC style: per sphere, the sums of its bonds'
// translational and rotational stiffnesses; Itasca PFC 6, "Timestep Determination"):
// gathered during setup passes, checked against the deck's time step, refused when above.
#pragma once

#include <string>
#include <vector>

#include "flatjoint.h"
#include "lammps.h"

namespace fjl {

class TimeStepCheck {
public:
  // fraction: accepted dt / critical dt (flatjointTimestepFraction); warns when above 1
  void configure(LAMMPS_NS::LAMMPS* lmp, double fraction);
  void begin(int nlocal);                       // a setup pass starts
  // the bond between a (lower tag) and b, p in canonical order; ghosts (>= nlocal) are skipped
  void add(int a, int b, int nlocal, const fj::Pair& p, const fj::BondParams& bp);
  // at the end of the setup pass: reports dt_crit, refuses too large a step; returns dt_crit
  // (0 when there is no bond)
  double finish(LAMMPS_NS::LAMMPS* lmp);
  double fraction() const { return fraction_; }

  // The largest time step that prints to 6 significant digits and is still <= limit.
  static std::string accepted_step(double limit);

private:
  double fraction_ = 1.0;
  std::vector<double> k_trans_, k_rot_;  // per owned atom
};

}  // namespace fjl
