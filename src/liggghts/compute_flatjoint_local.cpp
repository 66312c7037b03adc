#include "compute_flatjoint_local.h"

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
  for_each_bond(lmp, *bond, [&](int, int, double*) { ++n; });
  if (n > rows_allocated_) {
    memory->destroy(array_local);
    rows_allocated_ = n;
    memory->create(array_local, rows_allocated_, kColumns, "flatjoint/local:array");
  }
  size_local_rows = n;
  int row = 0;
  for_each_bond(lmp, *bond, [&](int i, int j, double* h) {
    const fj::Pair p = bond->canonical_pair(i, j);
    const fj::BondParams bp = bond->params(atom->type[i], atom->type[j], p.r1, p.r2);
    const fj::Result r = fj::update(h, p, bp, layout, 0.0, false, update->ntimestep);
    const fj::Vec3 d = p.x2 - p.x1;
    const fj::Vec3 nrm = d.normalized();
    const fj::Vec3 centre = p.x1 + 0.5 * (d.norm() + p.r1 - p.r2) * nrm;
    const int intact = fj::bonded_elements(h, layout);
    double* out = array_local[row++];
    out[0] = std::min(atom->tag[i], atom->tag[j]);
    out[1] = std::max(atom->tag[i], atom->tag[j]);
    for (int c = 0; c < 3; ++c) {
      out[2 + c] = centre[c];
      out[5 + c] = nrm[c];
    }
    out[8] = intact;
    out[9] = fj::failed_tension(h);
    out[10] = fj::failed_shear(h);
    out[11] = intact == layout.size() ? 0 : (intact > 0 ? 1 : 2);
    out[12] = h[fj::slot::kStepFirst];
    out[13] = h[fj::slot::kStepLast];
    out[14] = h[fj::slot::kTensile];
    out[15] = h[fj::slot::kCohesion];
    out[16] = bp.rb;
    out[17] = r.normal_force;
    out[18] = (r.force2 - r.force2.dot(nrm) * nrm).norm();
  });
}

double ComputeFlatJointLocal::memory_usage() {
  return static_cast<double>(rows_allocated_) * kColumns * sizeof(double);
}

}  // namespace fjl
