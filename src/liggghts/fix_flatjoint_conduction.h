// fix ID group flatjoint/conduction timestep DT [every N] [ramp yes|no] [crack F] [gradient gx gy gz]
//                                   [convection GROUP h H fluid Tf [area A]]
// Heat conduction through the flat joints (src/kernel/conduction.h): every N mechanical steps
// the temperatures Temp of the group's spheres advance by DT seconds of physical time,
// explicitly, from the heat each bond's conducting elements carry, k a (T2 - T1) / L, and the
// heat a convective surface group exchanges with a fluid, h A (Tf - T); spheres outside the group
// keep their temperatures (prescribed ones: set them with fix flatjoint/temperature or `set`).
// With `ramp yes` (the default) the change of an increment reaches the spheres over the N steps that
// follow it, linearly, so the mechanics sees no sudden jump of the radii; it relaxes in between
// (the two time scales: docs/fix_flatjoint_conduction.md).
// DT above the stable increment min C / (sum G + h A), C = m c, is refused at each run's set-up.
// Per-atom sums are formed in the order of the partners' tags: 1 and N ranks, and a restart,
// give the same temperatures. A periodic cell with `gradient` carries the macroscopic
// temperature gradient across its faces (apparent conductivity). compute_vector: 1 physical
// time [s], 2 increments, 3 stable increment [s], 4-6 mean heat flux over the box [W/m^2],
// 7 heat the convective surface took in [J], 8 mean temperature of the group [K].
// With LIGGGHTS' fix heat/gran/conduction in the deck (unbonded contacts) the two share LIGGGHTS'
// clock: `timestep` must be the deck's time step and `every 1`; the bonds' and the surface's heat
// then join that fix's per-atom heat flow, a bonded pair is taken out of its contact sum, and
// LIGGGHTS integrates the temperatures (HeatGranContacts).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "atom_columns.h"
#include "flatjoint.h"
#include "heat_gran_contacts.h"

namespace fjl {

class FlatJointBond;

class FixFlatJointConduction : public FixWithAtomColumns<2> {
public:
  FixFlatJointConduction(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_integrate() override;  // the last increment's temperatures, ramped over its N steps
  void post_force(int) override;  // with fix heat/gran/conduction: the bonds' heat into its sum
  void end_of_step() override;
  double compute_vector(int n) override;
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

private:
  struct Flow {  // heat into an owned sphere from one partner [W]
    int atom;
    int partner_tag;
    double watts;
  };
  struct Conductor {  // a bond in canonical order (first: the lower tag), its law and conductivity
    int first, second;
    fj::Pair p;
    fj::BondParams bp;
    double conductivity;
  };
  Conductor conductor(int i, int j) const;
  void parse(int narg, char** arg);
  void read_capacities();
  void check_conductivity() const;
  void refuse_held_atoms() const;
  double* temperatures() const;
  void collect_flows(std::vector<Flow>& flows, double* flux_sum);
  double convective_area(int i) const;
  double stable_increment();
  void advance();
  void check_one_clock() const;
  void add_to_contact_flow();
  void take_bonded_pairs_out_of_contacts(double* q, double** qd) const;
  void add_contact_conductances(std::vector<double>& g) const;

  double dt_ = 0;          // physical time per increment [s]
  double crack_ = 0;       // conductance factor of failed, closed elements
  double gradient_[3] = {0, 0, 0};
  bool with_gradient_ = false;
  int surface_group_ = -1, surface_bit_ = 0;  // convective surface
  double h_ = 0, fluid_ = 0, area_total_ = 0, area_scale_ = 1;
  std::string surface_name_;

  FlatJointBond* bond_ = nullptr;
  LAMMPS_NS::Fix* temp_fix_ = nullptr;
  std::vector<double> capacity_;  // c per type, 1-based [J/(kg K)]
  double stable_ = 0;             // stable increment at the last set-up [s]
  double time_ = 0;               // physical time so far [s]
  long increments_ = 0;
  double flux_[3] = {0, 0, 0};    // mean heat flux at the last increment [W/m^2]
  double convected_ = 0;          // heat into the spheres through the surface so far [J]
  double mean_ = 0;               // mean temperature of the group at the last increment [K]
  std::vector<Flow> flows_;
  std::unique_ptr<HeatGranContacts> contacts_;  // the deck's fix heat/gran/conduction, if any
  bool ramp_ = true;          // `ramp yes`: each increment's change spread over its N steps
  long last_increment_ = -1;  // step of the last increment (-1: none yet)
  // columns_ per owned atom: the temperature at the last increment's start and the one it reaches
  // N steps later (both in restarts: a restart within a ramp continues it)
  enum { kFrom = 0, kTo = 1 };
};

}  // namespace fjl
