#include "fix_flatjoint_thermal.h"

#include <cmath>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "fix_property_atom.h"
#include "flatjoint_messages.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace fjl {

FixFlatJointThermal::FixFlatJointThermal(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 3) refuse(lmp, "fix flatjoint/thermal is created by cohesion flatjoint; it takes no arguments");
  restart_peratom = 1;
  comm_forward = 2;  // radius, strain
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
}

FixFlatJointThermal::~FixFlatJointThermal() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(r_ref_);
  memory->destroy(strain_);
}

int FixFlatJointThermal::setmask() { return FixConst::PRE_FORCE; }

void FixFlatJointThermal::configure(const std::vector<double>& alpha, double reference_temperature) {
  alpha_ = alpha;
  t_ref_ = reference_temperature;
}

const double* FixFlatJointThermal::temperatures() const { return temp_fix_ ? temp_fix_->vector_atom : nullptr; }

void FixFlatJointThermal::init() {
  // found once per run; its array is read each step (the fix may reallocate it when atoms grow)
  temp_fix_ = modify->find_fix_property("Temp", "property/atom", "scalar", 0, 0, style, false);
  if (!temperatures())
    refuse(lmp, "pair_style gran ... cohesion flatjoint: flatjointThermalExpansion needs a temperature per atom: "
                "fix flatjoint/temperature, fix heat/gran, or 'fix Temp all property/atom Temp scalar yes yes no T0'");
}

void FixFlatJointThermal::expand() {
  const double* temp = temperatures();
  double* radius = atom->radius;
  const int* type = atom->type;
  int bad = -1;
  for (int i = 0; i < atom->nlocal; ++i) {
    const double t = temp[i];
    if (!(t >= 0) || !std::isfinite(t)) {
      bad = i;
      break;
    }
    if (r_ref_[i] == 0) r_ref_[i] = radius[i];  // first seen: the data file's radius is at T_ref
    strain_[i] = alpha_[type[i]] * (t - t_ref_);  // thermal strain alpha (T - T_ref)
    radius[i] = r_ref_[i] * (1 + strain_[i]);
  }
  if (bad >= 0)
    stop_here(lmp, "flatjoint: atom " + std::to_string(atom->tag[bad]) + " has the temperature " + num(temp[bad]) +
                       " K at step " + std::to_string(update->ntimestep) +
                       ": absolute temperatures must be finite and >= 0; the run stopped here");
  comm->forward_comm_fix(this);
}

int FixFlatJointThermal::pack_comm(int n, int* list, double* buf, int, int*) {
  int m = 0;
  for (int k = 0; k < n; ++k) {
    buf[m++] = atom->radius[list[k]];
    buf[m++] = strain_[list[k]];
  }
  return 2;  // LIGGGHTS 3.8: values per atom, not in all (as fix property/atom returns)
}

void FixFlatJointThermal::unpack_comm(int n, int first, double* buf) {
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    atom->radius[i] = buf[m++];
    strain_[i] = buf[m++];
  }
}

void FixFlatJointThermal::grow_arrays(int nmax) {
  memory->grow(r_ref_, nmax, "flatjoint/thermal:r_ref");
  memory->grow(strain_, nmax, "flatjoint/thermal:strain");
  for (int i = nmax_; i < nmax; ++i) r_ref_[i] = strain_[i] = 0;
  nmax_ = nmax;
}

void FixFlatJointThermal::copy_arrays(int i, int j, int) {
  r_ref_[j] = r_ref_[i];
  strain_[j] = strain_[i];
}

void FixFlatJointThermal::set_arrays(int i) { r_ref_[i] = strain_[i] = 0; }

int FixFlatJointThermal::pack_exchange(int i, double* buf) {
  buf[0] = r_ref_[i];
  buf[1] = strain_[i];
  return 2;
}

int FixFlatJointThermal::unpack_exchange(int nlocal, double* buf) {
  r_ref_[nlocal] = buf[0];
  strain_[nlocal] = buf[1];
  return 2;
}

int FixFlatJointThermal::pack_restart(int i, double* buf) {
  buf[0] = 2;
  buf[1] = r_ref_[i];
  return 2;
}

void FixFlatJointThermal::unpack_restart(int nlocal, int nth) {
  double** extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  r_ref_[nlocal] = extra[nlocal][m + 1];
}

double FixFlatJointThermal::memory_usage() { return 2.0 * atom->nmax * sizeof(double); }

}  // namespace fjl
