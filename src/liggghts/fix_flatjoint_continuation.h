// fix flatjoint/continuation: created by "cohesion flatjoint" itself (ID FJ_CONTINUATION).
// Makes a run that continues another (a second 'run' command, or a run after read_restart)
// take the very same steps as one uninterrupted run. At a run's setup LIGGGHTS recomputes
// every force from the current state; velocity-dependent forces (damping) then see full-step
// instead of half-step velocities and the bond states are re-evaluated, both a last-bit change
// that grows into a different fracture. So the forces and torques of the last step are kept
// per atom, with the positions, velocities and spins they belong to, migrated with the atoms
// and written to restart files; at the next setup, if every atom is where and as fast as it was
// (bit for bit, on every rank: position, velocity, spin, radius, mass, type, the atom count),
// the property/global values and the force-changing fixes are the same and no bond was retired
// at this setup, they replace the recomputed ones. Any other change made between the runs keeps
// the recomputed forces.
#pragma once

#include "fix.h"

namespace fjl {

constexpr const char* kContinuationId = "FJ_CONTINUATION";

class FixFlatJointContinuation : public LAMMPS_NS::Fix {
public:
  FixFlatJointContinuation(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  ~FixFlatJointContinuation() override;
  int setmask() override { return 0; }
  void setup(int) override;
  void post_run() override;

  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int) override;
  int pack_exchange(int i, double* buf) override;
  int unpack_exchange(int nlocal, double* buf) override;
  int pack_restart(int i, double* buf) override;
  void unpack_restart(int nlocal, int nth) override;
  int size_restart(int) override { return kRow + 1; }
  int maxsize_restart() override { return kRow + 1; }
  double memory_usage() override;

  // whether the last setup restored the previous run's forces (for the log and tests)
  bool restored() const { return restored_; }

private:
  // per atom: tag (0: nothing kept), force, torque, position, velocity, spin, the signature of
  // the bond laws, properties and force-changing fixes, radius, mass, type, the atom count
  static constexpr int kRow = 21;
  void keep(int i, double* row, double signature) const;
  bool matches(int i) const;
  double state_signature() const;
  bool later_fix_changes_forces() const;

  double** kept_ = nullptr;
  int nmax_kept_ = 0;
  double signature_now_ = 0;  // state_signature() at this setup
  bool restored_ = false;
};

}  // namespace fjl
