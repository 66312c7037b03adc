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
  void setup(int) override { damp(true); }
  void post_force(int) override { damp(false); }
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;
  // Energy the damping has taken out of this rank's atoms up to the end of the last step (and before,
  // from a restart file) [J]. Velocity Verlet applies the damped force of step n in two half kicks,
  // v_{n-1/2} -> v_n (this step) and v_n -> v_{n+1/2} (the next): each half kick's share is the work of
  // the removed force over the half kick's mean velocity, which is the kinetic energy change it
  // makes, so that kinetic energy at whole steps + stored + dissipated balances the work exactly.
  double dissipated_here() const { return dissipated_; }

private:
  void damp(bool setup);
  double alpha_ = 0;
  bool rotation_ = true;
  double dissipated_ = 0;  // this rank (with the restart file's total on rank 0)
  double pending_ = 0;     // the second half kick of the last damped force, counted at the next step
};

// The energy all fix damping/local of the deck have dissipated, all ranks (collective) [J].
double damping_dissipated(LAMMPS_NS::LAMMPS* lmp);

}  // namespace fjl
