#include "compute_flatjoint.h"

#include <mpi.h>

#include "bond_loop.h"
#include "fix_damping_local.h"
#include "fix_flatjoint_ledger.h"
#include "modify.h"
#include "update.h"

namespace fjl {

ComputeFlatJoint::ComputeFlatJoint(LAMMPS_NS::LAMMPS* lmp, int& iarg, int narg, char** arg)
    : Compute(lmp, iarg, narg, arg) {
  if (narg != 3)
    error->all(FLERR, "compute flatjoint takes no arguments: compute ID group flatjoint");
  vector_flag = 1;
  size_vector = 16;
  extvector = 0;
  vector = values_;
}

ComputeFlatJoint::~ComputeFlatJoint() {}

void ComputeFlatJoint::init() { require_flatjoint(lmp, "compute flatjoint"); }

void ComputeFlatJoint::compute_vector() {
  invoked_vector = update->ntimestep;
  FlatJointBond* bond = require_flatjoint(lmp, "compute flatjoint");
  const fj::Layout& layout = bond->layout();
  double local[6] = {0, 0, 0, 0, 0, 0};  // tracked, intact, partial, broken, stored energy, softening elements
  for_each_bond(lmp, *bond, [&](int i, int j, fj::ConstBondView b) {
    local[0] += 1;
    local[1 + b.damage_state(layout)] += 1;
    local[5] += b.softening();
    const fj::Pair p = bond->canonical_pair(i, j);
    const fj::Result r = fj::evaluate(b, p, bond->params(atom->type[i], atom->type[j], p.r1, p.r2), layout);
    local[4] += r.stored;
  });
  double global[6];
  MPI_Allreduce(local, global, 6, MPI_DOUBLE, MPI_SUM, world);
  double totals[FixFlatJointLedger::kTotals] = {};
  const int il = modify->find_fix(kLedgerId);
  if (il >= 0) static_cast<FixFlatJointLedger*>(modify->fix[il])->totals(totals);
  values_[0] = totals[FixFlatJointLedger::kInstalled];
  for (int k = 0; k < 4; ++k) values_[1 + k] = global[k];
  values_[5] = totals[FixFlatJointLedger::kFailedTension];
  values_[6] = totals[FixFlatJointLedger::kFailedShear];
  values_[7] = global[4];
  values_[8] = totals[FixFlatJointLedger::kReleased];
  values_[9] = totals[FixFlatJointLedger::kFriction];
  values_[10] = bond->critical_time_step();
  values_[11] = totals[FixFlatJointLedger::kFractureI];
  values_[12] = totals[FixFlatJointLedger::kFractureII];
  values_[13] = global[5];
  values_[14] = totals[FixFlatJointLedger::kSoftened];
  values_[15] = damping_dissipated(lmp);
}

}  // namespace fjl
