#include "fix_damping_local.h"

#include "flatjoint_messages.h"

#include <cstdlib>
#include <cstring>
#include <string>

#include "atom.h"
#include "damping.h"
#include "error.h"
#include "fix.h"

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
}

int FixDampingLocal::setmask() { return LAMMPS_NS::FixConst::POST_FORCE; }

void FixDampingLocal::post_force(int) {
  double **f = atom->f, **v = atom->v;
  const int* mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    for (int c = 0; c < 3; ++c) f[i][c] = fj::cundall_damped(f[i][c], v[i][c], alpha_);
  }
  if (!rotation_) return;
  double **t = atom->torque, **w = atom->omega;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    for (int c = 0; c < 3; ++c) t[i][c] = fj::cundall_damped(t[i][c], w[i][c], alpha_);
  }
}

}  // namespace fjl
