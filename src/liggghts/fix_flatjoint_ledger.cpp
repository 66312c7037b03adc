#include "fix_flatjoint_ledger.h"

#include <mpi.h>

#include <cstdio>

#include "comm.h"
#include "error.h"
#include "flatjoint_adapter.h"

namespace fjl {

namespace {
constexpr int kRestartDoubles = 6 + FixFlatJointLedger::kTotals;  // flag, step, nr, nal, weibull, softening, totals
}

FixFlatJointLedger::FixFlatJointLedger(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg) {
  if (narg != 3) error->all(FLERR, "fix flatjoint/ledger is created by cohesion flatjoint; it takes no arguments");
  restart_global = 1;
}

void FixFlatJointLedger::mark_installed(long step, int n_rings, int n_sectors, double weibull_signature,
                                        bool softening) {
  weibull_ = weibull_signature;
  softening_ = softening;
  installed_ = 1;
  install_step_ = step;
  rings_ = n_rings;
  sectors_ = n_sectors;
}

void FixFlatJointLedger::setup_pre_neighbor() {
  if (FlatJointBond* bond = FlatJointBond::of(lmp)) bond->retire_departed(false);
}

void FixFlatJointLedger::pre_neighbor() {
  if (FlatJointBond* bond = FlatJointBond::of(lmp)) bond->retire_departed(true);
}

void FixFlatJointLedger::totals(double out[kTotals]) const {
  MPI_Allreduce(local_, out, kTotals, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < kTotals; ++k) out[k] += base_[k];
}

void FixFlatJointLedger::write_restart(FILE* fp) {
  double list[kRestartDoubles];
  list[0] = installed_;
  list[1] = static_cast<double>(install_step_);
  list[2] = rings_;
  list[3] = sectors_;
  list[4] = weibull_;
  list[5] = softening_;
  totals(list + 6);
  if (comm->me == 0) {
    int size = kRestartDoubles * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), kRestartDoubles, fp);
  }
}

void FixFlatJointLedger::restart(char* buf) {
  const double* list = reinterpret_cast<const double*>(buf);
  installed_ = static_cast<int>(list[0]);
  install_step_ = static_cast<long>(list[1]);
  rings_ = static_cast<int>(list[2]);
  sectors_ = static_cast<int>(list[3]);
  weibull_ = list[4];
  softening_ = static_cast<int>(list[5]);
  for (int k = 0; k < kTotals; ++k) {
    base_[k] = list[6 + k];
    local_[k] = 0;
  }
}

}  // namespace fjl
