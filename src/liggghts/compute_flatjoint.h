// compute ID all flatjoint: global vector for thermo output (docs/compute_flatjoint.md)
//  1 bonds installed (cumulative)      6 element failures in tension (cumulative)
//  2 bonds tracked now                 7 element failures in shear (cumulative)
//  3 intact bonds                      8 elastic energy stored in the bonds [J]
//  4 partly damaged bonds              9 energy released by element failures (cumulative) [J]
//  5 fully broken bonds               10 energy dissipated by friction (cumulative) [J]
// 11 critical time step found at the last run's setup [s]
// 12, 13 energy dissipated by fracture in mode I, mode II (cumulative; 12 + 13 = 9) [J]
// 14 elements softening now     15 elements that started to soften (cumulative)
// 16 energy dissipated by fix damping/local (cumulative) [J]
#pragma once

#include "compute.h"

namespace fjl {

class ComputeFlatJoint : public LAMMPS_NS::Compute {
public:
  ComputeFlatJoint(LAMMPS_NS::LAMMPS* lmp, int& iarg, int narg, char** arg);
  ~ComputeFlatJoint() override;
  void init() override;
  void compute_vector() override;

private:
  double values_[16];
};

}  // namespace fjl
