#include "compute_flatjoint_local.h"

#include "bond_columns.h"
#include "bond_loop.h"
#include "memory.h"
#include "update.h"

namespace fjl {

ComputeFlatJointLocal::ComputeFlatJointLocal(LAMMPS_NS::LAMMPS* lmp, int& iarg, int narg, char** arg)
    : Compute(lmp, iarg, narg, arg) {
  if (narg != 3)
    error->all(FLERR, "compute flatjoint/local takes no arguments: compute ID group flatjoint/local");
  local_flag = 1;
  size_local_cols = kColumns;
  size_local_rows = 0;
  array_local = nullptr;
}

ComputeFlatJointLocal::~ComputeFlatJointLocal() { memory->destroy(array_local); }

void ComputeFlatJointLocal::init() { require_flatjoint(lmp, "compute flatjoint/local"); }

void ComputeFlatJointLocal::compute_local() {
  invoked_local = update->ntimestep;
  FlatJointBond* bond = require_flatjoint(lmp, "compute flatjoint/local");
  const fj::Layout& layout = bond->layout();
  int n = 0;
  for_each_bond(lmp, *bond, [&](int, int, fj::ConstBondView) { ++n; });
  if (n > rows_allocated_) {
    memory->destroy(array_local);
    rows_allocated_ = n;
    memory->create(array_local, rows_allocated_, kColumns, "flatjoint/local:array");
  }
  size_local_rows = n;
  int row = 0;
  for_each_bond(lmp, *bond, [&](int i, int j, fj::ConstBondView b) {
    namespace col = fj::columns;
    const fj::Pair p = bond->canonical_pair(i, j);
    const fj::BondParams bp = bond->params(atom->type[i], atom->type[j], p.r1, p.r2);
    const fj::Result r = fj::evaluate(b, p, bp, layout);
    const fj::Vec3 d = p.x2 - p.x1;
    const fj::Vec3 nrm = d.normalized();
    const fj::Vec3 centre = p.x1 + 0.5 * (d.norm() + p.r1 - p.r2) * nrm;
    const int intact = b.bonded_elements(layout);
    double* out = array_local[row++];
    out[col::kTag1] = std::min(atom->tag[i], atom->tag[j]);
    out[col::kTag2] = std::max(atom->tag[i], atom->tag[j]);
    for (int c = 0; c < 3; ++c) {
      out[col::kCentreX + c] = centre[c];
      out[col::kNormalX + c] = nrm[c];
    }
    out[col::kIntact] = intact;
    out[col::kFailedTension] = b.failed_tension();
    out[col::kFailedShear] = b.failed_shear();
    out[col::kState] = b.damage_state(layout);
    out[col::kStepFirst] = b.step_first_failure();
    out[col::kStepLast] = b.step_last_failure();
    out[col::kTensileStrength] = b.tensile_strength();
    out[col::kCohesion] = b.cohesion();
    out[col::kRadius] = bp.rb;
    out[col::kNormalForce] = r.normal_force;
    out[col::kShearForce] = (r.force2 - r.force2.dot(nrm) * nrm).norm();
    const bool i_lower = atom->tag[i] < atom->tag[j];
    out[col::kType1] = atom->type[i_lower ? i : j];
    out[col::kType2] = atom->type[i_lower ? j : i];
    out[col::kSoftening] = b.softening();
    out[col::kDamage] = b.mean_damage(layout);
  });
}

double ComputeFlatJointLocal::memory_usage() {
  return static_cast<double>(rows_allocated_) * kColumns * sizeof(double);
}

}  // namespace fjl
