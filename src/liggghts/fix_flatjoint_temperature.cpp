#include "fix_flatjoint_temperature.h"

#include <mpi.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "fix_property_atom.h"
#include "flatjoint_messages.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

using namespace LAMMPS_NS;

namespace fjl {

namespace {

constexpr const char* kUsage = " (usage: fix ID group flatjoint/temperature ramp Ta Tb rate R | field v_name)";

}  // namespace

FixFlatJointTemperature::FixFlatJointTemperature(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  const std::string me = "fix flatjoint/temperature: ";
  if (narg < 5) refuse(lmp, me + "missing arguments" + kUsage);
  const std::string mode = arg[3];
  if (mode == "ramp") {
    if (narg != 8 || strcmp(arg[6], "rate") != 0) refuse(lmp, me + "ramp takes Ta Tb rate R" + kUsage);
    if (!parse_number(arg[4], ta_) || ta_ < 0)
      refuse(lmp, me + "Ta " + arg[4] + ": must be an absolute temperature >= 0 K");
    if (!parse_number(arg[5], tb_) || tb_ < 0)
      refuse(lmp, me + "Tb " + arg[5] + ": must be an absolute temperature >= 0 K");
    if (!parse_number(arg[7], rate_) || rate_ <= 0) refuse(lmp, me + "rate " + arg[7] + ": must be > 0 K/s");
  } else if (mode == "field") {
    if (narg != 5 || strncmp(arg[4], "v_", 2) != 0) refuse(lmp, me + "field takes one atom-style variable v_name" + kUsage);
    ramp_ = false;
    variable_ = arg[4] + 2;
  } else {
    refuse(lmp, me + "unknown mode " + mode + ": allowed ramp, field" + kUsage);
  }
  restart_global = 1;
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;
}

void FixFlatJointTemperature::post_create() { create_temperature_property(); }  // add_fix is not re-entrant

int FixFlatJointTemperature::setmask() { return FixConst::POST_INTEGRATE; }

void FixFlatJointTemperature::create_temperature_property() {
  if (modify->find_fix_property("Temp", "property/atom", "scalar", 0, 0, style, false)) return;
  const std::string t0 = ramp_ ? num(ta_) : "0";
  const char* args[9] = {"Temp", "all", "property/atom", "Temp", "scalar", "yes", "yes", "no", t0.c_str()};
  modify->add_fix(9, const_cast<char**>(args));
}

double* FixFlatJointTemperature::temperatures() const {
  Fix* f = modify->find_fix_property("Temp", "property/atom", "scalar", 0, 0, style, false);
  if (!f) refuse(lmp, "fix flatjoint/temperature: the per-atom property Temp was removed");
  return f->vector_atom;
}

double FixFlatJointTemperature::ramp_temperature(double elapsed) const {
  const double span = tb_ - ta_;
  const double reached = rate_ * elapsed;  // T = Ta + sign(Tb - Ta) R t until Tb, then Tb
  return reached >= std::fabs(span) ? tb_ : ta_ + (span > 0 ? reached : -reached);
}

void FixFlatJointTemperature::init() {
  if (!ramp_) {
    const int ivar = input->variable->find(const_cast<char*>(variable_.c_str()));
    if (ivar < 0) refuse(lmp, "fix flatjoint/temperature: field v_" + variable_ + ": no such variable");
    if (!input->variable->atomstyle(ivar))
      refuse(lmp, "fix flatjoint/temperature: field v_" + variable_ + ": must be an atom-style variable");
  }
  apply();
}

void FixFlatJointTemperature::post_integrate() {
  elapsed_ += update->dt;
  apply();
}

void FixFlatJointTemperature::apply() {
  double* temp = temperatures();
  const int nlocal = atom->nlocal;
  const int* mask = atom->mask;
  if (ramp_) {
    const double t = ramp_temperature(elapsed_);
    for (int i = 0; i < nlocal; ++i)
      if (mask[i] & groupbit) temp[i] = t;
    return;
  }
  values_.resize(nlocal > 0 ? nlocal : 1);
  std::vector<double>& values = values_;
  input->variable->compute_atom(input->variable->find(const_cast<char*>(variable_.c_str())), igroup, values.data(), 1, 0);
  double local[2] = {0, 0}, all[2];
  for (int i = 0; i < nlocal; ++i)
    if (mask[i] & groupbit) {
      if (!(values[i] >= 0) || !std::isfinite(values[i]))  // a temperature below 0 K or nan stops every deck, not only thermal ones
        stop_here(lmp, "fix flatjoint/temperature: field v_" + variable_ + " gives atom " +
                           std::to_string(atom->tag[i]) + " the temperature " + num(values[i]) + " K at step " +
                           std::to_string(update->ntimestep) +
                           ": absolute temperatures must be finite and >= 0; the run stopped here");
      temp[i] = values[i];
      local[0] += values[i];
      local[1] += 1;
    }
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  field_mean_ = all[1] > 0 ? all[0] / all[1] : 0;
}

double FixFlatJointTemperature::compute_scalar() { return ramp_ ? ramp_temperature(elapsed_) : field_mean_; }

void FixFlatJointTemperature::write_restart(FILE* fp) {
  if (comm->me != 0) return;
  const int size = sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(&elapsed_, sizeof(double), 1, fp);
}

void FixFlatJointTemperature::restart(char* buf) { memcpy(&elapsed_, buf, sizeof(double)); }

}  // namespace fjl
