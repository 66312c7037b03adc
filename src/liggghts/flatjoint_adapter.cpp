#include "flatjoint_adapter.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "fix_contact_history.h"
#include "fix_flatjoint_bonds.h"
#include "fix_flatjoint_continuation.h"
#include "contact_model_constants.h"
#include "error.h"
#include "fix_flatjoint_ledger.h"
#include "fix_flatjoint_thermal.h"
#include "fix_flatjoint_weibull.h"
#include "flatjoint_messages.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_gran.h"
#include "update.h"

#include "pointers.h"
using namespace LAMMPS_NS;
#include "contact_model_base.h"  // needs LAMMPS_NS names in scope
using LIGGGHTS::ContactModels::ForceData;
using LIGGGHTS::ContactModels::SurfacesCloseData;
using LIGGGHTS::ContactModels::SurfacesIntersectData;

namespace fjl {

namespace {

constexpr const char* kCaller = "pair_style gran ... cohesion flatjoint";

// Bonds may move at most this fraction of the bond range in one step (a blow-up otherwise).
constexpr double kBlowUpFraction = 0.5;

// The internal fix of this ID, created with the given style when the deck has none (restart files
// restore its state into the new one).
Fix* internal_fix(LAMMPS* lmp, const char* id, const char* style) {
  if (lmp->modify->find_fix(id) < 0) {
    const char* args[3] = {id, "all", style};
    lmp->modify->add_fix(3, const_cast<char**>(args));
  }
  return lmp->modify->fix[lmp->modify->find_fix(id)];
}

std::map<LAMMPS*, FlatJointBond*>& instances() {
  static std::map<LAMMPS*, FlatJointBond*> m;
  return m;
}

}  // namespace

FlatJointBond::FlatJointBond(LAMMPS* lmp, LIGGGHTS::IContactHistorySetup* hsetup,
                             LIGGGHTS::ContactModels::ContactModelBase* cmb)
    : Pointers(lmp) {
  // LIGGGHTS' contact history holds one value per contact: the handle of the pair's bond in the
  // add-on's bond table (fix_flatjoint_bonds.h; 0: none), which never flips sign
  offset_ = hsetup->add_history_value("fj_bond", "0");
  cmb->add_history_offset("flatjoint", offset_);
  instances()[lmp] = this;
  static long serials = 0;
  serial_ = ++serials;
  // read_restart unpacks contact history (pair init_style) before connectToProperties runs:
  // make its pages fit already, with room for the other models' few history values
  const int dnum_bound = 1 + 32;
  if (static_cast<long>(neighbor->oneatom) * dnum_bound > neighbor->pgsize) {
    neighbor->oneatom = neighbor->pgsize / dnum_bound;
    neighbor->old_oneatom = neighbor->oneatom;
  }
}

FlatJointBond::~FlatJointBond() {
  auto it = instances().find(lmp);
  if (it != instances().end() && it->second == this) instances().erase(it);
}

FlatJointBond* FlatJointBond::of(LAMMPS* lmp) {
  auto it = instances().find(lmp);
  return it == instances().end() ? nullptr : it->second;
}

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
  // exact sums is ~1e-24 of these, their range 1e9 times them (exact_sum.h)
  const double emax = deck_.laws.max_modulus();
  sums_.set_scales(emax * rmax * rmax, emax * rmax * rmax * rmax);
}

// ------------------------------------------------------------------ per pass

void FlatJointBond::ensure_rebuilt() const {
  if (bonds_ && bonds_->stale()) bonds_->rebuild(offset_);
}

void FlatJointBond::beginPass(SurfacesIntersectData& sidata) {
  ensure_rebuilt();
  setup_pass_ = sidata.computeflag && update->setupflag;
  installing_ = sidata.computeflag && ledger_ && !ledger_->installed();
  installed_here_ = 0;
  // the sums replace the pair style's own force update, unless something reads the per-contact
  // forces on their way (compute pair/gran/local, contact-force storage, CFD coupling, relax)
  PairGran* pg = static_cast<PairGran*>(force->pair);
  // (and not before the sums' scales are known: a deck that starts without atoms)
  exact_ = deck_.settings.exact_sums && scales_set_ && sidata.computeflag && !pg->cpl() && !pg->storeContactForces() &&
           !pg->storeContactForcesStress() && !pg->store_sum_normal_force();
  if (exact_) sums_.reserve(atom->nlocal);
  if (installing_) bonds_->store().reserve_more(installation_candidates());
  if (installing_ && weibull_) weibull_->begin_installation();
  if (setup_pass_) timestep_.begin(atom->nlocal);
  if (setup_pass_) snap_back_.begin();
  // the bonds in a loop of their own; the pair style's loop is shown the unbonded entries alone
  own_loop_ = own_loop_allowed() && bonds_->hide_bonded_entries();
  if (own_loop_) advance_all(sidata);
}

void FlatJointBond::endPass(SurfacesIntersectData&) {
  if (own_loop_) bonds_->show_bonded_entries();
  own_loop_ = false;
  if (exact_) flush_sums();
  exact_ = false;
  if (installing_) {
    ledger_->add(FixFlatJointLedger::kInstalled, static_cast<double>(installed_here_));
    ledger_->mark_installed(update->ntimestep, layout_.rings(), layout_.sectors(),
                            weibull_ ? weibull_->signature() : 0.0, softening_);
    report_installation();
    if (weibull_) weibull_->report_installation();
    installing_ = false;
    bonds_->rebuild(offset_);  // the new bonds out of the pair style's loop from the next pass on
  }
  if (setup_pass_) critical_dt_ = timestep_.finish(lmp);
  if (setup_pass_ && softening_) snap_back_.finish(lmp);
  setup_pass_ = false;
}

// Neighbour entries within their installation gap: the bonds this pass will install, so that
// the table is allocated once at its size (peak memory is what large specimens run out of).
int FlatJointBond::installation_candidates() const {
  PairGran* pg = static_cast<PairGran*>(force->pair);
  if (!pg->list) return 0;
  NeighList* list = pg->list;
  double** x = atom->x;
  int n = 0;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; ++jj) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double radsum = atom->radius[i] + atom->radius[j];
      const double gap = deck_.laws.at(atom->type[i], atom->type[j]).m.gap + 1e-9 * radsum;
      if (dx * dx + dy * dy + dz * dz <= (radsum + gap) * (radsum + gap)) ++n;
    }
  }
  return n;
}

void FlatJointBond::report_installation() {
  double mine = static_cast<double>(installed_here_), all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  const double natoms = static_cast<double>(atom->natoms);
  say(lmp, "flatjoint: installed " + num(all) + " bonds at step " + std::to_string(update->ntimestep) +
               " (mean bond coordination " + num(natoms > 0 ? 2.0 * all / natoms : 0.0) + ", " +
               std::to_string(layout_.rings()) + " x " + std::to_string(layout_.sectors()) +
               " elements); no bond is installed later");
}

// ------------------------------------------------------------------ per pair

fj::BondParams FlatJointBond::params(int itype, int jtype, double r1, double r2) const {
  const Law& law = deck_.laws.at(itype, jtype);
  return fj::make_params(law.m, law.tan_phi, r1, r2);
}

fj::Pair FlatJointBond::canonical_pair(int i, int j) const {
  const bool i_first = atom->tag[i] < atom->tag[j];
  return canonical_pair_ordered(i_first ? i : j, i_first ? j : i);
}

fj::Pair FlatJointBond::canonical_pair_ordered(int a, int b) const {
  fj::Pair p;
  canonical_pair_into(a, b, p);
  return p;
}

void FlatJointBond::canonical_pair_into(int a, int b, fj::Pair& p) const {
  p.x1 = fj::Vec3(atom->x[a][0], atom->x[a][1], atom->x[a][2]);
  p.x2 = fj::Vec3(atom->x[b][0], atom->x[b][1], atom->x[b][2]);
  p.w1 = fj::Vec3(atom->omega[a][0], atom->omega[a][1], atom->omega[a][2]);
  p.w2 = fj::Vec3(atom->omega[b][0], atom->omega[b][1], atom->omega[b][2]);
  p.r1 = atom->radius[a];
  p.r2 = atom->radius[b];
  if (thermal_) {
    p.e1 = thermal_->strain(a);
    p.e2 = thermal_->strain(b);
  }
}

bool FlatJointBond::is_owner_copy(int i, int j) const {
  // newton off: a pair with a ghost partner is computed on two ranks (or twice across a
  // periodic boundary); the copy whose owned atom has the lower tag is the one that counts
  return j < atom->nlocal || atom->tag[i] < atom->tag[j];
}

bool FlatJointBond::bonded_or_installed(SurfacesCloseData& d) {
  if (!d.contact_history) return false;
  double* h = d.contact_history + offset_;
  const int r = static_cast<int>(*h) - 1;
  fj::BondStore& store = bonds_->store();
  if (r >= 0 && r < store.size()) {
    // the table is in the pair loop's order: the next bond's state follows this one
    store.prefetch(r + 1);
    if (store.bonded(r)) {
      current_ = r;
      return true;
    }
  }
  if (!installing_) return false;
  const Law& law = deck_.laws.at(d.itype, d.jtype);
  const fj::Pair p = canonical_pair(d.i, d.j);
  // the two copies of a pair across a periodic boundary differ in the last bits of x2 - x1:
  // a tolerance of 1e-9 (R1 + R2) keeps them from disagreeing on an exactly touching pair
  if (!fj::within_installation_gap(p, law.m.gap + 1e-9 * (p.r1 + p.r2))) return false;
  install_bond(d, h);
  return true;
}

void FlatJointBond::install_bond(SurfacesCloseData& d, double* h) {
  const Law& law = deck_.laws.at(d.itype, d.jtype);
  double tensile = law.m.tensile, cohesion = law.m.cohesion;
  if (weibull_) weibull_->draw(d.itype, d.jtype, atom->tag[d.i], atom->tag[d.j], tensile, cohesion);
  current_ = bonds_->add_bond(d.i, d.j);
  *h = current_ + 1;
  fj::install(bonds_->store().view(current_), layout_, canonical_pair(d.i, d.j), tensile, cohesion);
  if (!is_owner_copy(d.i, d.j)) return;
  ++installed_here_;
  if (weibull_) weibull_->record(d.itype, d.jtype, tensile, cohesion);
}

void FlatJointBond::non_finite(int a, int b) {
  stop_here(lmp, "flatjoint: non-finite force or torque (or one beyond 3e4 E*_max R_max^2, the range of the exact "
                 "sums) in the contact between atoms " + std::to_string(atom->tag[a]) + " and " +
                     std::to_string(atom->tag[b]) + " at step " + std::to_string(update->ntimestep) +
                     " (check the time step and the positions); the run stopped here");
}

void FlatJointBond::snapped_back(int a, int b) {
  stop_here(lmp, "flatjoint: the softening law of the bond between atoms " + std::to_string(atom->tag[a]) + " and " +
                     std::to_string(atom->tag[b]) + " snaps back at step " + std::to_string(update->ntimestep) +
                     " (its spheres grew past the largest L the set-up allowed, by thermal expansion?); the run "
                     "stopped here (docs/cohesion_flatjoint.md, Softening)");
}

void FlatJointBond::blow_up(int a, int tag_b, const std::string& what) {
  stop_here(lmp, "flatjoint: blow-up at step " + std::to_string(update->ntimestep) + ": the bond between atoms " +
                     std::to_string(atom->tag[a]) + " and " + std::to_string(tag_b) + " " + what +
                     "; the time step " + num(update->dt) + " s is " +
                     num(critical_dt_ > 0 ? update->dt / critical_dt_ : 0.0) + " of the critical one " +
                     num(critical_dt_) + " s: lower it (or flatjointTimestepFraction); the run stopped here");
}

void FlatJointBond::count_failures(const fj::Result& r) {
  ledger_->add(FixFlatJointLedger::kFailedTension, r.new_tension);
  ledger_->add(FixFlatJointLedger::kFailedShear, r.new_shear);
  ledger_->add(FixFlatJointLedger::kReleased, r.released);
  ledger_->add(FixFlatJointLedger::kFriction, r.friction);
  ledger_->add(FixFlatJointLedger::kFractureI, r.fracture_I);
  ledger_->add(FixFlatJointLedger::kFractureII, r.fracture_II);
  ledger_->add(FixFlatJointLedger::kSoftened, r.new_softening);
}

void FlatJointBond::deliver(SurfacesCloseData& d, ForceData& fi, ForceData& fj_forces, bool opposite) {
  PairGran* pg = static_cast<PairGran*>(force->pair);
  const int i = d.i, j = d.j, nlocal = atom->nlocal;
  // the virial the pair style would have tallied from these forces (it now sees zeros)
  if (pg->evflag)
    pg->ev_tally_xyz(i, j, nlocal, 0, 0.0, 0.0, fi.delta_F[0], fi.delta_F[1], fi.delta_F[2], d.delta[0],
                     d.delta[1], d.delta[2]);
  const double relax_i = pg->relax(i), relax_j = j < nlocal ? pg->relax(j) : 1.0;
  bool ok;
  if (opposite && j < nlocal && relax_i == 1.0 && relax_j == 1.0) {  // a bond: f_j = -f_i exactly
    ok = sums_.add_pair(i, j, fi.delta_F, fi.delta_torque, fj_forces.delta_torque);
  } else {
    auto add = [&](int a, const ForceData& fd, double relax) {
      double f[3], t[3];
      for (int c = 0; c < 3; ++c) {
        f[c] = relax * fd.delta_F[c];
        t[c] = relax * fd.delta_torque[c];
      }
      return sums_.add(a, f, t);
    };
    ok = add(i, fi, relax_i) && (j >= nlocal || add(j, fj_forces, relax_j));
  }
  if (!ok) non_finite(i, j);
  fi.reset();
  fj_forces.reset();
  // delivered: the pair style has nothing left to add (it still adds the zeros of a touching pair)
  d.has_force_update = false;
}

void FlatJointBond::deliver_unbonded(SurfacesCloseData& d, ForceData& fi, ForceData& fj_forces) {
  if (exact_ && d.has_force_update) deliver(d, fi, fj_forces, false);
}

void FlatJointBond::flush_sums() {
  double** f = atom->f;
  double** t = atom->torque;
  for (int i = 0; i < atom->nlocal; ++i) {
    double fs[3], ts[3];
    sums_.take(i, fs, ts);
    for (int c = 0; c < 3; ++c) {
      f[i][c] += fs[c];
      t[i][c] += ts[c];
    }
  }
}

void FlatJointBond::retire_departed(bool in_run) {
  if (!in_run) retired_at_setup_ = 0;
  if (!bonds_ || !ledger_ || !ledger_->installed() || offset_ < 0) return;
  fj::BondStore& store = bonds_->store();
  const long step = static_cast<long>(update->ntimestep);
  double** x = atom->x;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i)
    for (int rec : bonds_->records_of(i)) {
      if (!store.bonded(rec)) continue;
      const fj::BondView bond = store.view(rec);
      const int tag_j = static_cast<int>(store.other_tag(rec, atom->tag[i]));
      int j = atom->map(tag_j);
      double gap = 1e300;
      if (j >= 0) {
        j = domain->closest_image(i, j);
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz), radsum = atom->radius[i] + atom->radius[j];
        if (dist < neighbor->contactDistanceFactor * radsum) continue;  // the pair loop sees it
        gap = dist - radsum;
      }
      // within a run a bond is retired while the pair is still visited (the contact distance
      // reaches 10 % beyond the range); one that left unseen jumped that margin in one step (a
      // partner not found at all was removed: lost through a boundary, deleted by a fix)
      if (in_run && j >= 0)
        blow_up(i, tag_j, "left its range " + num(range_gap_) + " m unseen, to a gap of " + num(gap) +
                              " m, within one step");
      // a partner beyond the ghost cut-off is taken with this atom's type and radius for its
      // stiffness (docs: "Bond range")
      const int jtype = j >= 0 ? atom->type[j] : atom->type[i];
      const bool i_first = atom->tag[i] < tag_j;
      const fj::Pair now = j >= 0 ? canonical_pair_ordered(i_first ? i : j, i_first ? j : i) : canonical_pair_ordered(i, i);
      const fj::Result r = fj::retire(bond, now, params(atom->type[i], jtype, now.r1, now.r2), layout_, step);
      // each bond once: on its lower tag's owner, or where its one record is shared by both owners
      if (atom->tag[i] < tag_j || (j >= 0 && j < nlocal)) count_failures(r);
      if (!in_run) ++retired_at_setup_;
    }
}

// One bond's step (or evaluation, commit false) between owned atom i and atom j: the kernel, the
// blow-up and range checks, failures counted, the time step's stiffness; the forces in r.
FlatJointBond::BondStep FlatJointBond::step_bond(int rec, int i, int j, bool commit) {
  BondStep s;
  s.i_first = atom->tag[i] < atom->tag[j];
  const fj::Pair p = canonical_pair_ordered(s.i_first ? i : j, s.i_first ? j : i);
  const fj::BondParams bp = params(atom->type[i], atom->type[j], p.r1, p.r2);
  const fj::BondView bond = bonds_->store().view(rec);
  s.r = commit ? fj::advance(bond, p, bp, layout_, update->dt, static_cast<long>(update->ntimestep))
               : fj::evaluate(bond, p, bp, layout_);
  finish_step(rec, i, j, commit, p, bp, s);
  return s;
}

// What follows a bond's kernel step: the checks, the range, the counts (s.r holds its result).
void FlatJointBond::finish_step(int rec, int i, int j, bool commit, const fj::Pair& p, const fj::BondParams& bp,
                                BondStep& s) {
  fj::BondStore& store = bonds_->store();
  const fj::BondView bond = store.view(rec);
  const long step = static_cast<long>(update->ntimestep);
  fj::Result& r = s.r;
  // a bond that jumps a good part of its range in one step is integrating unstably (the first
  // step of a run may carry a displacement the deck made between runs)
  if (commit && r.motion > kBlowUpFraction * range_gap_ && update->ntimestep > update->firststep + 1)
    blow_up(i, atom->tag[j], "moved by " + num(r.motion) + " m in one step, more than " + num(kBlowUpFraction) +
                                 " of its range " + num(range_gap_) + " m");
  if (commit && r.gap > range_gap_) {  // leaving the tracked range: whatever holds breaks
    const fj::Result br = fj::break_remaining(bond, p, bp, layout_, step);
    r.new_tension += br.new_tension;
    r.released += br.released;
    r.force1 = br.force1;
    r.force2 = br.force2;
    r.torque1 = br.torque1;
    r.torque2 = br.torque2;
    s.retire = true;
  }
  if (commit) store.keep_shears(rec);  // a bond whose first element failed gets its shear block
  if (!std::isfinite(r.force2.squaredNorm() + r.torque1.squaredNorm() + r.torque2.squaredNorm()))
    non_finite(i, j);
  if (r.snap_back && !setup_pass_) snapped_back(i, j);  // (the set-up's own check names the worst bond)
  if (commit && (r.new_tension || r.new_shear || r.new_softening || r.friction > 0 || r.released > 0) &&
      is_owner_copy(i, j))
    count_failures(r);
  if (setup_pass_) timestep_.add(s.i_first ? i : j, s.i_first ? j : i, atom->nlocal, p, bp);
  if (setup_pass_ && bp.soft) snap_back_.add(p, bp, bond.tensile_strength(), bond.cohesion(), atom->type[i], atom->type[j]);
  // a fully broken bond out of range is forgotten: the pair meets again, if ever, as an unbonded
  // contact of the deck's models, and LIGGGHTS drops the history at the next build
  if (s.retire) bond.forget();
}

void FlatJointBond::apply_bond(SurfacesCloseData& d, ForceData& fi, ForceData& fj_forces) {
  const BondStep s = step_bond(current_, d.i, d.j, d.computeflag && d.shearupdate);
  ForceData& f1 = s.i_first ? fi : fj_forces;
  ForceData& f2 = s.i_first ? fj_forces : fi;
  for (int c = 0; c < 3; ++c) {
    f1.delta_F[c] += s.r.force1[c];
    f1.delta_torque[c] += s.r.torque1[c];
    f2.delta_F[c] += s.r.force2[c];
    f2.delta_torque[c] += s.r.torque2[c];
  }
  if (d.contact_flags) *d.contact_flags |= LIGGGHTS::ContactModels::CONTACT_COHESION_MODEL;
  if (exact_) deliver(d, fi, fj_forces, true);
  else d.has_force_update = true;
  if (s.retire) {
    d.contact_history[offset_] = 0;
    if (d.contact_flags) *d.contact_flags &= ~LIGGGHTS::ContactModels::CONTACT_COHESION_MODEL;
    bonds_->mark_stale();  // its entry goes back among the unbonded ones before a pass of the own loop
  }
}

// Whether this pass may take the bonds out of the pair style's loop: not while bonds are being
// installed (they are found in it), nor when something reads each contact's force on its way
// (compute pair/gran/local, contact-force storage, CFD coupling, normal-force sums), nor where
// that loop visits pairs otherwise than by the spheres' radii (multicontact radii, non-spherical
// particles) or copies histories into entries (fix insert/stream/predefined).
bool FlatJointBond::own_loop_allowed() const {
  PairGran* pg = static_cast<PairGran*>(force->pair);
  return !installing_ && ledger_ && ledger_->installed() && !pg->cpl() && !pg->storeContactForces() &&
         !pg->storeContactForcesStress() && !pg->store_sum_normal_force() && !pg->storeSumDelta() &&
         !atom->shapetype_flag && modify->n_fixes_style("insert/stream/predefined") == 0;
}

// Every bond of the table in its order, outside the pair style's loop, as that loop would have
// visited it: pairs beyond the contact distance are not visited (retire_departed finds them). In
// a time step, intact bonds go kBatch at a time through the kernel side by side (bit for bit as
// one by one); each is then checked, counted and delivered in the table's order.
void FlatJointBond::advance_all(const SurfacesIntersectData& sidata) {
  const std::vector<FixFlatJointBonds::Entry>& entries = bonds_->entries();
  fj::BondStore& store = bonds_->store();
  PairGran* pg = static_cast<PairGran*>(force->pair);
  const bool commit = sidata.computeflag && sidata.shearupdate;
  const double cdf2 = neighbor->contactDistanceFactor * neighbor->contactDistanceFactor;
  const long step = static_cast<long>(update->ntimestep);
  double** x = atom->x;
  const double* radius = atom->radius;
  const int n = store.size();
  bool forgot = false;

  struct Lane {
    int rec, i, j;
    double delta[3];
  };
  Lane lane[fj::kBatch];
  const fj::BondView unset(nullptr, nullptr);
  fj::BondView views[fj::kBatch] = {unset, unset, unset, unset};
  static_assert(fj::kBatch == 4, "one initialiser per lane");
  fj::Pair pairs[fj::kBatch];
  fj::BondParams params_of[fj::kBatch];
  fj::Result results[fj::kBatch];
  BondStep steps[fj::kBatch];
  int filled = 0;

  auto deliver_result = [&](const Lane& l, const fj::Result& r, bool i_first) {
    const fj::Vec3& fi = i_first ? r.force1 : r.force2;
    const fj::Vec3& ti = i_first ? r.torque1 : r.torque2;
    const fj::Vec3& tj = i_first ? r.torque2 : r.torque1;
    deliver_bond(l.i, l.j, fi.data(), ti.data(), tj.data(), l.delta, sidata.computeflag, pg);
  };
  auto deliver_lane = [&](const Lane& l, const BondStep& s) {
    deliver_result(l, s.r, s.i_first);
    if (s.retire) {
      const FixFlatJointBonds::Entry& e = entries[l.rec];
      pg->listgranhistory->firstdouble[e.i][pg->dnum() * e.jj + offset_] = 0;
      pg->listgranhistory->firstneigh[e.i][e.jj] &= ~LIGGGHTS::ContactModels::CONTACT_COHESION_MODEL;
      forgot = true;
    }
  };
  const fj::Material* materials[fj::kBatch];
  double tan_phis[fj::kBatch], r1s[fj::kBatch], r2s[fj::kBatch];
  auto flush = [&]() {
    fj::make_params(materials, tan_phis, r1s, r2s, filled, params_of);
    const unsigned done = fj::advance_intact(views, pairs, params_of, filled, layout_, update->dt, results);
    for (int k = 0; k < filled; ++k) {
      BondStep& s = steps[k];
      if ((done >> k) & 1u) {
        // an intact bond with finite forces in its range and no jump: nothing to check further
        const fj::Result& r = results[k];
        if (!setup_pass_ && !(r.motion > kBlowUpFraction * range_gap_) && !(r.gap > range_gap_) &&
            std::isfinite(r.force2.squaredNorm() + r.torque1.squaredNorm() + r.torque2.squaredNorm())) {
          deliver_result(lane[k], r, s.i_first);
          continue;
        }
        s.r = r;
      } else {
        // (a view of its own now: an earlier lane's first failure may have moved the shear blocks)
        s.r = fj::advance(store.view(lane[k].rec), pairs[k], params_of[k], layout_, update->dt, step);
      }
      finish_step(lane[k].rec, lane[k].i, lane[k].j, true, pairs[k], params_of[k], s);
      deliver_lane(lane[k], s);
    }
    filled = 0;
  };

  double** omega = atom->omega;
  constexpr int kAhead = 8;  // the atoms of the bond this many records ahead are fetched now
  for (int rec = 0; rec < n; ++rec) {
    store.prefetch(rec + 1);
    if (rec + kAhead < n && entries[rec + kAhead].i >= 0) {
      const FixFlatJointBonds::Entry& ahead = entries[rec + kAhead];
      __builtin_prefetch(x[ahead.j]);
      __builtin_prefetch(omega[ahead.j]);
      __builtin_prefetch(x[ahead.i]);
      __builtin_prefetch(omega[ahead.i]);
      if (exact_) sums_.prefetch(ahead.j);
    }
    if (!store.bonded(rec)) continue;
    const FixFlatJointBonds::Entry& e = entries[rec];
    const int i = e.i, j = e.j;
    Lane l{rec, i, j, {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]}};
    const double rsq = l.delta[0] * l.delta[0] + l.delta[1] * l.delta[1] + l.delta[2] * l.delta[2];
    const double radsum = radius[i] + radius[j];
    if (rsq >= cdf2 * radsum * radsum) continue;
    if (!commit) {  // set-up and output passes: evaluate, one by one
      BondStep s = step_bond(rec, i, j, false);
      deliver_lane(l, s);
      continue;
    }
    BondStep& s = steps[filled];
    s.retire = false;
    s.i_first = atom->tag[i] < atom->tag[j];
    canonical_pair_into(s.i_first ? i : j, s.i_first ? j : i, pairs[filled]);
    const Law& law = deck_.laws.at(atom->type[i], atom->type[j]);
    materials[filled] = &law.m;
    tan_phis[filled] = law.tan_phi;
    r1s[filled] = pairs[filled].r1;
    r2s[filled] = pairs[filled].r2;
    views[filled] = store.view(rec);
    lane[filled] = l;
    if (++filled == fj::kBatch) flush();
  }
  if (filled > 0) flush();
  // a forgotten bond's entry goes back among the unbonded ones before the next pass
  if (forgot) bonds_->mark_stale();
}

// A bond's forces on owned atom i and on j (f_j = -f_i exactly), delivered as the pair style
// would: the virial tallied, into the exact sums or onto the atoms (j only when owned).
void FlatJointBond::deliver_bond(int i, int j, const double* fi, const double* ti, const double* tj,
                                 const double* delta, bool computeflag, PairGran* pg) {
  const int nlocal = atom->nlocal;
  if (pg->evflag) pg->ev_tally_xyz(i, j, nlocal, 0, 0.0, 0.0, fi[0], fi[1], fi[2], delta[0], delta[1], delta[2]);
  if (!computeflag) return;
  const double relax_i = pg->relax(i), relax_j = j < nlocal ? pg->relax(j) : 1.0;
  const double fj[3] = {-fi[0], -fi[1], -fi[2]};
  if (exact_) {
    bool ok;
    if (j < nlocal && relax_i == 1.0 && relax_j == 1.0) {
      ok = sums_.add_pair(i, j, fi, ti, tj);
    } else {
      auto add = [&](int a, const double* f0, const double* t0, double relax) {
        double f[3], t[3];
        for (int c = 0; c < 3; ++c) {
          f[c] = relax * f0[c];
          t[c] = relax * t0[c];
        }
        return sums_.add(a, f, t);
      };
      ok = add(i, fi, ti, relax_i) && (j >= nlocal || add(j, fj, tj, relax_j));
    }
    if (!ok) non_finite(i, j);
    return;
  }
  double** f = atom->f;
  double** t = atom->torque;
  for (int c = 0; c < 3; ++c) {
    f[i][c] += relax_i * fi[c];
    t[i][c] += relax_i * ti[c];
  }
  if (j >= nlocal) return;
  for (int c = 0; c < 3; ++c) {
    f[j][c] += relax_j * fj[c];
    t[j][c] += relax_j * tj[c];
  }
}

}  // namespace fjl
