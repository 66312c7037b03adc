// compute ID all flatjoint/local: one row per bond for dump local (docs/compute_flatjoint.md)
//  1 id1  2 id2 (id1 < id2)   3-5 interface centre x y z   6-8 normal n (from id1 to id2)
//  9 bonded elements  10 failed in tension  11 failed in shear  12 state (0 intact,
//  1 partly damaged, 2 fully broken)  13 step of first failure  14 step of last failure
//  (-1: none)  15 tensile strength t [Pa]  16 cohesion c [Pa]  17 interface radius R_b [m]
//  18 normal force, tension positive [N]  19 shear force magnitude [N]
#pragma once

#include "bond_columns.h"

#include "compute.h"

namespace fjl {

class ComputeFlatJointLocal : public LAMMPS_NS::Compute {
public:
  static constexpr int kColumns = fj::columns::kCount;
  ComputeFlatJointLocal(LAMMPS_NS::LAMMPS* lmp, int& iarg, int narg, char** arg);
  ~ComputeFlatJointLocal() override;
  void init() override;
  void compute_local() override;
  double memory_usage() override;

private:
  int rows_allocated_ = 0;
};

}  // namespace fjl
