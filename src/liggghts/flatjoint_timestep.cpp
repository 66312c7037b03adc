#include "flatjoint_timestep.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "atom.h"
#include "flatjoint_messages.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace fjl {

void TimeStepCheck::configure(LAMMPS* lmp, double fraction) {
  fraction_ = fraction;
  if (fraction_ > 1.0)
    lmp->error->warning(FLERR, ("flatjoint: flatjointTimestepFraction " + num(fraction_) +
                                " > 1 allows time steps above the critical one; runs may blow up")
                                   .c_str());
}

void TimeStepCheck::begin(int nlocal) {
  k_trans_.assign(nlocal, 0.0);
  k_rot_.assign(nlocal, 0.0);
}

void TimeStepCheck::add(int a, int b, int nlocal, const fj::Pair& p, const fj::BondParams& bp) {
  const double dist = (p.x2 - p.x1).norm();
  const double c1 = 0.5 * (dist + p.r1 - p.r2), c2 = dist - c1;  // levers to the interface centre
  if (a < nlocal) {
    const fj::Stiffness s = fj::bond_stiffness(bp, c1);
    k_trans_[a] += s.translational;
    k_rot_[a] += s.rotational;
  }
  if (b < nlocal) {
    const fj::Stiffness s = fj::bond_stiffness(bp, c2);
    k_trans_[b] += s.translational;
    k_rot_[b] += s.rotational;
  }
}

double TimeStepCheck::finish(LAMMPS* lmp) {
  // dt_crit = min over bonded spheres of sqrt(m / sum k_t) and sqrt(I / sum k_r), I = 2/5 m r^2
  double local[2] = {1e300, 1e300};
  Atom* atom = lmp->atom;
  for (int i = 0; i < static_cast<int>(k_trans_.size()) && i < atom->nlocal; ++i) {
    if (k_trans_[i] <= 0) continue;
    const double m = atom->rmass[i], r = atom->radius[i];
    local[0] = std::min(local[0], std::sqrt(m / k_trans_[i]));
    local[1] = std::min(local[1], std::sqrt(0.4 * m * r * r / k_rot_[i]));
  }
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MIN, lmp->world);
  if (global[0] >= 1e300) return 0;  // no bonds
  const double crit = std::min(global[0], global[1]);
  const double dt = lmp->update->dt;
  say(lmp, "flatjoint: critical time step " + num(crit) + " s (translational " + num(global[0]) +
               " s, rotational " + num(global[1]) + " s); time step " + num(dt) + " s = " + num(dt / crit) +
               " of it (limit " + num(fraction_) + ")");
  if (dt > fraction_ * crit)
    refuse(lmp, "flatjoint: timestep " + num(dt) + " s is above the stable limit " + num(fraction_ * crit) +
                    " s of the stiffest bond (critical time step " + num(crit) + " s x safe fraction " +
                    num(fraction_) + "); set timestep <= " + accepted_step(fraction_ * crit));
  return crit;
}

std::string TimeStepCheck::accepted_step(double limit) {
  const int e = static_cast<int>(std::floor(std::log10(limit))) - 5;
  for (double m = std::floor(limit / std::pow(10.0, e)); m > 0; m -= 1) {
    char b[32];
    snprintf(b, sizeof b, "%.6g", m * std::pow(10.0, e));
    if (strtod(b, nullptr) <= limit) return b;
  }
  return num(limit);
}

}  // namespace fjl
