#include "fix_damping_local.h"

#include "flatjoint_messages.h"

#include <cstdlib>
#include <cstring>
#include <string>

#include <mpi.h>

#include "atom.h"
#include "comm.h"
#include "damping.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "update.h"

namespace fjl {

FixDampingLocal::FixDampingLocal(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  const char* usage = " (usage: fix ID group damping/local alpha A [rotation yes|no])";
  bool have_alpha = false;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) refuse(lmp, "fix damping/local: " + key + " needs a value" + usage);
    const std::string value = arg[iarg + 1];
    if (key == "alpha") {
      char* end = nullptr;
      alpha_ = strtod(value.c_str(), &end);
      if (!end || *end || *fj::check_damping(alpha_))
        refuse(lmp, "fix damping/local: alpha " + value + ": must be a number in [0, 1)" + usage);
      have_alpha = true;
    } else if (key == "rotation") {
      if (value != "yes" && value != "no")
        refuse(lmp, "fix damping/local: rotation " + value + ": allowed yes, no" + usage);
      rotation_ = value == "yes";
    } else {
      refuse(lmp, "fix damping/local: unknown keyword " + key + usage);
    }
  }
  if (!have_alpha) refuse(lmp, std::string("fix damping/local: missing keyword alpha") + usage);
  if (rotation_ && (!atom->omega_flag || !atom->torque_flag))
    error->all(FLERR, "fix damping/local: rotation yes needs an atom style with omega and torque");
  if (!atom->rmass_flag || !atom->radius_flag)
    error->all(FLERR, "fix damping/local needs per-atom masses and radii (atom_style granular or sphere)");
  restart_global = 1;
}

int FixDampingLocal::setmask() { return LAMMPS_NS::FixConst::POST_FORCE; }

void FixDampingLocal::damp(bool setup) {
  double **f = atom->f, **v = atom->v;
  const int* mask = atom->mask;
  const double dt = update->dt;
  const double* m = atom->rmass;
  // the removed force's work over the two half kicks it makes: the velocity here is v_{n-1/2} (at a
  // set-up: v_n, and only the second half kick follows), v_n = v + dt f / 2m, v_{n+1/2} = v + dt f / m
  double first = 0, second = 0;
  auto tally = [&](double removed, double vel, double accel) {
    if (!setup) first += 0.5 * dt * removed * (vel + 0.25 * dt * accel);
    second += 0.5 * dt * removed * (setup ? vel + 0.25 * dt * accel : vel + 0.75 * dt * accel);
  };
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    for (int c = 0; c < 3; ++c) {
      const double damped = fj::cundall_damped(f[i][c], v[i][c], alpha_);
      tally(damped - f[i][c], v[i][c], damped / m[i]);
      f[i][c] = damped;
    }
  }
  if (rotation_) {
    double **t = atom->torque, **w = atom->omega;
    const double* r = atom->radius;
    for (int i = 0; i < atom->nlocal; ++i) {
      if (!(mask[i] & groupbit)) continue;
      const double inertia = 0.4 * m[i] * r[i] * r[i];  // a solid sphere, as fix nve/sphere
      for (int c = 0; c < 3; ++c) {
        const double damped = fj::cundall_damped(t[i][c], w[i][c], alpha_);
        tally(damped - t[i][c], w[i][c], damped / inertia);
        t[i][c] = damped;
      }
    }
  }
  // (a set-up drops the last run's second half kick: that run ended before it, and this set-up's force replaces it)
  dissipated_ -= first + (setup ? 0.0 : pending_);
  pending_ = second;
}

void FixDampingLocal::write_restart(FILE* fp) {
  double all = 0;
  MPI_Allreduce(&dissipated_, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  const int size = sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(&all, sizeof(double), 1, fp);
}

void FixDampingLocal::restart(char* buf) {
  dissipated_ = comm->me == 0 ? *reinterpret_cast<const double*>(buf) : 0.0;
}

double damping_dissipated(LAMMPS_NS::LAMMPS* lmp) {
  double mine = 0, all = 0;
  for (int k = 0; k < lmp->modify->nfix; ++k)
    if (strcmp(lmp->modify->fix[k]->style, "damping/local") == 0)
      mine += static_cast<FixDampingLocal*>(lmp->modify->fix[k])->dissipated_here();
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, lmp->world);
  return all;
}

}  // namespace fjl
