#include "fix_flatjoint_continuation.h"

#include "flatjoint_messages.h"

#include <mpi.h>

#include <cstring>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "flatjoint_adapter.h"
#include "fnv1a.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

namespace fjl {

FixFlatJointContinuation::FixFlatJointContinuation(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg) {
  if (narg != 3)
    error->all(FLERR, "fix flatjoint/continuation is created by cohesion flatjoint; it takes no arguments");
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
}

FixFlatJointContinuation::~FixFlatJointContinuation() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(kept_);
}

void FixFlatJointContinuation::keep(int i, double* row, double signature) const {
  row[0] = atom->tag[i];
  for (int c = 0; c < 3; ++c) {
    row[1 + c] = atom->f[i][c];
    row[4 + c] = atom->torque[i][c];
    row[7 + c] = atom->x[i][c];
    row[10 + c] = atom->v[i][c];
    row[13 + c] = atom->omega[i][c];
  }
  row[16] = signature;
  row[17] = atom->radius[i];
  row[18] = atom->rmass[i];
  row[19] = atom->type[i];
  row[20] = static_cast<double>(atom->natoms);
}

// The bond laws and properties (the adapter's signature) and the force-changing fixes (IDs and
// styles): what else the last forces depend on.
double FixFlatJointContinuation::state_signature() const {
  const FlatJointBond* bond = FlatJointBond::of(lmp);
  std::uint64_t h = fj::kFnvBasis;
  const double laws = bond ? bond->law_signature() : 0.0;
  h = fj::fnv1a(&laws, sizeof laws, h);
  for (int k = 0; k < modify->nfix; ++k) {
    if (!(modify->fmask[k] & LAMMPS_NS::FixConst::POST_FORCE)) continue;
    const LAMMPS_NS::Fix* f = modify->fix[k];
    h = fj::fnv1a(f->id, strlen(f->id) + 1, h);
    h = fj::fnv1a(f->style, strlen(f->style) + 1, h);
  }
  return fj::signature52(h);
}

bool FixFlatJointContinuation::matches(int i) const {
  const double* row = kept_[i];
  if (row[0] != atom->tag[i] || row[16] != signature_now_ || row[17] != atom->radius[i] ||
      row[18] != atom->rmass[i] || row[19] != atom->type[i] || row[20] != static_cast<double>(atom->natoms))
    return false;
  for (int c = 0; c < 3; ++c)
    if (row[7 + c] != atom->x[i][c] || row[10 + c] != atom->v[i][c] || row[13 + c] != atom->omega[i][c])
      return false;
  return true;
}

// A fix defined after this one would add its setup forces on top of restored totals.
bool FixFlatJointContinuation::later_fix_changes_forces() const {
  bool after = false;
  for (int k = 0; k < modify->nfix; ++k) {
    if (modify->fix[k] == this) {
      after = true;
      continue;
    }
    if (after && (modify->fmask[k] & LAMMPS_NS::FixConst::POST_FORCE)) return true;
  }
  return false;
}

void FixFlatJointContinuation::post_run() {
  const double signature = state_signature();
  for (int i = 0; i < atom->nlocal; ++i) keep(i, kept_[i], signature);
}

void FixFlatJointContinuation::setup(int) {
  signature_now_ = state_signature();
  const FlatJointBond* bond = FlatJointBond::of(lmp);
  // bonds retired at this setup (pairs moved apart or deleted) took forces with them
  int mismatch = later_fix_changes_forces() || (bond && bond->retired_at_setup() > 0) ? 1 : 0;
  for (int i = 0; i < atom->nlocal && !mismatch; ++i) mismatch = !matches(i);
  int any = 0;
  MPI_Allreduce(&mismatch, &any, 1, MPI_INT, MPI_MAX, world);
  restored_ = any == 0 && atom->natoms > 0;
  if (!restored_) return;
  say(lmp, "flatjoint: this run continues the last one exactly (its last forces kept)");
  for (int i = 0; i < atom->nlocal; ++i)
    for (int c = 0; c < 3; ++c) {
      atom->f[i][c] = kept_[i][1 + c];
      atom->torque[i][c] = kept_[i][4 + c];
    }
}

void FixFlatJointContinuation::grow_arrays(int nmax) {
  memory->grow(kept_, nmax, kRow, "flatjoint/continuation:kept");
  for (int i = nmax_kept_; i < nmax; ++i) kept_[i][0] = 0;  // new rows keep nothing
  nmax_kept_ = nmax;
}

void FixFlatJointContinuation::copy_arrays(int i, int j, int) { memcpy(kept_[j], kept_[i], kRow * sizeof(double)); }

int FixFlatJointContinuation::pack_exchange(int i, double* buf) {
  memcpy(buf, kept_[i], kRow * sizeof(double));
  return kRow;
}

int FixFlatJointContinuation::unpack_exchange(int nlocal, double* buf) {
  memcpy(kept_[nlocal], buf, kRow * sizeof(double));
  return kRow;
}

int FixFlatJointContinuation::pack_restart(int i, double* buf) {
  // within a run (restart every N steps) the state now is the last step's; between runs, what
  // the last run left (a command since may have moved the atoms: setup then finds the mismatch)
  buf[0] = kRow + 1;
  if (update->whichflag != 0) keep(i, buf + 1, state_signature());
  else memcpy(buf + 1, kept_[i], kRow * sizeof(double));
  return kRow + 1;
}

void FixFlatJointContinuation::unpack_restart(int nlocal, int nth) {
  double** extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  memcpy(kept_[nlocal], &extra[nlocal][m + 1], kRow * sizeof(double));
}

double FixFlatJointContinuation::memory_usage() { return static_cast<double>(atom->nmax) * kRow * sizeof(double); }

}  // namespace fjl
