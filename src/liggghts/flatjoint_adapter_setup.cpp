// FlatJointBond's set-up at each init (connectToProperties): the properties, the internal fixes
// (ledger, bond table, continuation, thermal strains), the Weibull fix, the contact range and the
// history pages; every refusal before the first step.
#include <mpi.h>

#include <algorithm>
#include <cstring>

#include "atom.h"
#include "fix_flatjoint_bonds.h"
#include "fix_flatjoint_continuation.h"
#include "fix_flatjoint_ledger.h"
#include "fix_flatjoint_thermal.h"
#include "fix_flatjoint_weibull.h"
#include "flatjoint_adapter.h"
#include "flatjoint_messages.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_gran.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace fjl {

namespace {

constexpr const char* kCaller = "pair_style gran ... cohesion flatjoint";

// The internal fix of this ID, created with the given style when the deck has none (restart files
// restore its state into the new one).
Fix* internal_fix(LAMMPS* lmp, const char* id, const char* style) {
  if (lmp->modify->find_fix(id) < 0) {
    const char* args[3] = {id, "all", style};
    lmp->modify->add_fix(3, const_cast<char**>(args));
  }
  return lmp->modify->fix[lmp->modify->find_fix(id)];
}

}  // namespace

// ------------------------------------------------------------------ init

void FlatJointBond::connectToProperties(PropertyRegistry&) {
  // (atom_style and newton pair are checked by LIGGGHTS' pair gran before this runs)
  if (atom->map_style == 0)
    refuse(lmp, std::string(kCaller) + ": needs an atom map to find bond partners: "
                "add 'atom_modify map array' (or hash) before the box is created");
  refuse_units_other_than_si();
  deck_ = read_properties(lmp);
  layout_ = fj::Layout(deck_.settings.rings, deck_.settings.sectors);
  law_signature_ = property_signature(lmp, deck_);
  timestep_.configure(lmp, deck_.settings.timestep_fraction);
  softening_ = false;
  for (const Law& law : deck_.laws.all()) softening_ = softening_ || fj::softens(law.m);
  attach_ledger();
  bonds_ = bonds_fix(lmp);
  bonds_->store().set_elements(layout_.size(), softening_);
  attach_thermal();
  claim_ledger();
  find_weibull();
  set_contact_range();
  fit_history_pages();
}

// The properties (Pa, m, deg, K), the time-step check and the post tools are in SI: a deck in
// `units cgs` (or any other) would read 78e9 "Pa" as barye, so it is refused, not converted.
void FlatJointBond::refuse_units_other_than_si() {
  const char* style = update->unit_style ? update->unit_style : "(none)";
  if (strcmp(style, "si") != 0)
    refuse(lmp, std::string(kCaller) + ": units " + style +
                    ": allowed si only (the flat-joint properties are in Pa, m, degrees and K); "
                    "put 'units si' before the box is created");
}

void FlatJointBond::attach_ledger() {
  // the ledger (restart-safe installation flag and totals): created once, restored by read_restart
  ledger_ = static_cast<FixFlatJointLedger*>(internal_fix(lmp, kLedgerId, "flatjoint/ledger"));
  if (deck_.settings.exact_sums) internal_fix(lmp, kContinuationId, "flatjoint/continuation");  // exact continuation
  if (ledger_->installed() &&
      (ledger_->rings() != layout_.rings() || ledger_->sectors() != layout_.sectors()))
    refuse(lmp, std::string(kCaller) + ": flatjointElements " + std::to_string(layout_.rings()) + " " +
                    std::to_string(layout_.sectors()) + " differs from the layout " + std::to_string(ledger_->rings()) +
                    " " + std::to_string(ledger_->sectors()) + " the bonds were installed with");
  if (ledger_->installed() && ledger_->softening() != softening_)
    refuse(lmp, std::string(kCaller) + ": the bonds were installed at step " + std::to_string(ledger_->install_step()) +
                    (softening_ ? " with brittle elements; flatjointFractureEnergy now makes them soften"
                                : " with softening elements (flatjointFractureEnergy); without it they would be brittle") +
                    ": keep the fracture energies given (or not) from the first run on (their values may change)");
}

void FlatJointBond::attach_thermal() {
  thermal_ = nullptr;
  const std::vector<double>* alpha = deck_.expansion();
  if (!alpha) return;  // no thermal expansion: no fix, no cost
  thermal_ = static_cast<FixFlatJointThermal*>(internal_fix(lmp, kThermalId, "flatjoint/thermal"));
  thermal_->configure(*alpha, deck_.settings.reference_temperature);
}

void FlatJointBond::claim_ledger() {
  if (ledger_->installed() && ledger_->owner() != 0 && ledger_->owner() != serial_)
    refuse(lmp, "pair_style gran ... cohesion flatjoint: pair_style was issued again after the bonds "
                       "were installed at step " + std::to_string(ledger_->install_step()) +
                       "; LIGGGHTS drops the contact history, and with it every bond, with the old pair "
                       "style: issue pair_style once (pair_coeff and the property fixes may change between runs)");
  ledger_->set_owner(serial_);
}

void FlatJointBond::find_weibull() {
  weibull_ = nullptr;
  for (int k = 0; k < modify->nfix; ++k) {
    if (strcmp(modify->fix[k]->style, "flatjoint/weibull") != 0) continue;
    if (weibull_) refuse(lmp, "fix flatjoint/weibull: only one may be defined (use its pair keyword for type pairs)");
    weibull_ = static_cast<FixFlatJointWeibull*>(modify->fix[k]);
  }
  if (weibull_) weibull_->init();  // its per-type table is needed before Modify::init
  if (!ledger_->installed()) return;
  const double installed_with = ledger_->weibull_signature();
  if (weibull_ && installed_with == 0)
    refuse(lmp, "fix flatjoint/weibull: the bonds were installed at step " +
                       std::to_string(ledger_->install_step()) +
                       " without it; strengths are drawn once, at installation: define the fix "
                       "before the first run");
  if (weibull_ && installed_with != weibull_->signature())
    refuse(lmp, "fix flatjoint/weibull: the bonds were installed at step " +
                       std::to_string(ledger_->install_step()) +
                       " with other Weibull parameters; keep the fix as it was (or remove it: "
                       "the drawn strengths are in the restart file)");
}

void FlatJointBond::fit_history_pages() {
  // LIGGGHTS 3.8.0's fix contact/history allocates pages of neighbor->pgsize doubles for
  // chunks of oneatom x dnum doubles and crashes when a chunk does not fit a page: the default
  // 2000 x dnum > 100000 once the deck's models keep more than 50 history values per contact
  // (the flat joint keeps one, its handle). Lower 'one' to what fits.
  const int dnum = static_cast<PairGran*>(force->pair)->dnum();
  if (dnum > 0 && static_cast<long>(neighbor->oneatom) * dnum > neighbor->pgsize) {
    const int one = neighbor->pgsize / dnum;
    say(lmp, "flatjoint: neigh_modify one lowered from " + std::to_string(neighbor->oneatom) +
                 " to " + std::to_string(one) + " so that " + std::to_string(dnum) +
                 " history values per contact fit a page of " + std::to_string(neighbor->pgsize) +
                 " (raise neigh_modify page for more neighbours per atom)");
    neighbor->oneatom = one;
  }
  // Neighbor::init re-creates every list (dropping all contact history, hence every bond)
  // whenever oneatom/pgsize differ from old_oneatom/old_pgsize, and 3.8.0 updates those only
  // inside neigh_modify: after any 'neigh_modify one|page' each new run would lose the bonds.
  // The lists are (re)made at the first init anyway; mark the sizes as current.
  neighbor->old_oneatom = neighbor->oneatom;
  neighbor->old_pgsize = neighbor->pgsize;
}

void FlatJointBond::set_contact_range() {
  double local[2] = {1e300, 0}, global[2];  // smallest radius, -largest radius
  for (int i = 0; i < atom->nlocal; ++i) {
    local[0] = std::min(local[0], atom->radius[i]);
    local[1] = std::min(local[1], -atom->radius[i]);
  }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MIN, world);
  const double rmin = global[0];
  if (rmin >= 1e300) return;  // no atoms yet: the range is set at the next init
  set_force_scales(-global[1]);
  scales_set_ = true;
  const double gmax = deck_.laws.max_gap();
  // bonds are tracked up to a surface gap of 2 g_max + 0.05 R_min (docs: "bond range"); the
  // contact distance reaches 10 % beyond it, so every pair is still visited when it leaves
  range_gap_ = 2.0 * gmax + 0.05 * rmin;
  neighbor->register_contact_dist_factor(1.0 + 1.1 * range_gap_ / (2.0 * rmin));
}

void FlatJointBond::set_force_scales(double rmax) {
  // the force of a bond at unit strain, E*_max R_max^2, and its moment: the resolution of the
  // exact sums is ~1e-24 of these, their range ~3e4 times them (exact_sum.h)
  const double emax = deck_.laws.max_modulus();
  sums_.set_scales(emax * rmax * rmax, emax * rmax * rmax * rmax);
}

}  // namespace fjl
