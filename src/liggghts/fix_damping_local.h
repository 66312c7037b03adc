// fix ID group damping/local alpha A [rotation yes|no]
// Cundall's local non-viscous damping of forces and torques (docs/fix_damping_local.md). The
// fix only acts on its group, and a deck without it pays nothing.
#pragma once

#include "fix.h"

namespace fjl {

class FixDampingLocal : public LAMMPS_NS::Fix {
public:
  FixDampingLocal(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void setup(int vflag) override { post_force(vflag); }
  void post_force(int vflag) override;

private:
  double alpha_ = 0;
  bool rotation_ = true;
};

}  // namespace fjl
