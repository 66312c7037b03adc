#include "flatjoint_snap_back.h"

#include <mpi.h>

#include <algorithm>

#include "flatjoint_messages.h"
#include "law/softening.h"

using namespace LAMMPS_NS;

namespace fjl {

namespace {
double limit_of(const fj::Material& m, double tan_phi, double t, double c) {
  return fj::law::largest_length(fj::law::softening_law(m), m.emod, m.kratio, tan_phi, t, c);
}
}  // namespace

void SnapBackCheck::add(const fj::Pair& p, const fj::BondParams& bp, double tensile, double cohesion, int itype,
                        int jtype) {
  const fj::Material& m = *bp.soft;
  const double l = p.r1 + p.r2;
  Screen& s = screens_[&m];
  if (tensile > s.t || cohesion > s.c || s.limit == 0) {
    s.t = std::max(s.t, tensile);
    s.c = std::max(s.c, cohesion);
    s.limit = limit_of(m, bp.tan_phi, s.t, s.c);
  }
  if (l < s.limit) return;  // below the limit of a stronger bond: below its own
  const double limit = limit_of(m, bp.tan_phi, tensile, cohesion);
  const double ratio = l / limit;
  if (ratio < 1 || ratio <= worst_.ratio) return;
  worst_ = Worst{ratio, l, limit, tensile, cohesion, std::min(itype, jtype), std::max(itype, jtype), &m};
}

void SnapBackCheck::finish(LAMMPS* lmp) {
  struct {
    double ratio;
    int rank;
  } mine{worst_.ratio, lmp->comm->me}, all;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE_INT, MPI_MAXLOC, lmp->world);
  if (all.ratio < 1) return;
  double w[9] = {worst_.l, worst_.limit, worst_.t, worst_.c, 0, 0, 0, double(worst_.itype), double(worst_.jtype)};
  if (worst_.m) {
    w[4] = worst_.m->emod;
    w[5] = worst_.m->fracture_energy;
    w[6] = worst_.m->shear_fracture_energy;
  }
  MPI_Bcast(w, 9, MPI_DOUBLE, all.rank, lmp->world);
  refuse(lmp, "flatjoint: the softening law of atom types " + std::to_string(int(w[7])) + " " + std::to_string(int(w[8])) +
                  " would snap back: a bond of L = R1 + R2 = " + num(w[0]) + " m with t = " + num(w[2]) + " Pa, c = " +
                  num(w[3]) + " Pa, E* = " + num(w[4]) + " Pa, G_I = " + num(w[5]) + " J/m^2, G_II = " + num(w[6]) +
                  " J/m^2 holds more strain energy per area at its onset than it can dissipate (G_c < k_n delta_0^2 / 2)"
                  "; the largest L allowed is " + num(w[1]) + " m: use smaller spheres, larger fracture energies or "
                  "lower strengths (docs/cohesion_flatjoint.md, Softening)");
}

}  // namespace fjl
