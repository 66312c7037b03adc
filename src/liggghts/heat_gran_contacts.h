// LIGGGHTS' own contact conduction (fix heat/gran/conduction, LIGGGHTS 3.8) seen from fix
// flatjoint/conduction: the conductance that fix gives a touching pair, by its own settings and
// formula, so that a bonded pair conducts through its bond alone while every unbonded contact keeps
// LIGGGHTS' model (docs/fix_flatjoint_conduction.md, "Contacts: fix heat/gran/conduction").
#pragma once

namespace LAMMPS_NS {
class Fix;
class FixHeatGranCond;
class LAMMPS;
}  // namespace LAMMPS_NS

namespace fjl {

class HeatGranContacts {
public:
  // The deck's fix heat/gran/conduction (style heat/gran/conduction or heat/gran), or null.
  static LAMMPS_NS::Fix* find(LAMMPS_NS::LAMMPS* lmp);
  HeatGranContacts(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::Fix* fix);

  // Conductance [W/K] fix heat/gran/conduction gives the touching pair (i, j) this step:
  // 4 k_i k_j / (k_i + k_j) sqrt(A), A by its contact_area mode; 0 when it leaves the pair out
  // (neither atom in its group, no overlap, a conductivity below its cut-off).
  double conductance(int i, int j) const;
  // Its per-atom heat flow [W] of this step (zeroed by LIGGGHTS before the forces, integrated
  // with the deck's time step after them), and the directional flux it keeps beside it.
  double* heat_flow() const;
  double** directional_flow() const;
  const char* id() const;

private:
  LAMMPS_NS::LAMMPS* lmp_;
  LAMMPS_NS::FixHeatGranCond* fix_;
};

}  // namespace fjl
