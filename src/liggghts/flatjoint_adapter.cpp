#include "flatjoint_adapter.h"

#include <mpi.h>

#include <cmath>

#include "atom.h"
#include "domain.h"
#include "fix_flatjoint_bonds.h"
#include "contact_model_constants.h"
#include "fix_flatjoint_ledger.h"
#include "fix_flatjoint_thermal.h"
#include "fix_flatjoint_weibull.h"
#include "flatjoint_messages.h"
#include "flatjoint_own_loop.h"
#include "force.h"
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
  PairGran* pg = pair_ = static_cast<PairGran*>(force->pair);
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
  if (own_loop_) OwnLoop(*this, sidata.computeflag && sidata.shearupdate, sidata.computeflag).run();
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

// A pair-loop contact's forces into the exact sums; the pair style then has nothing left to add
// (it still adds the zeros of a touching pair).
void FlatJointBond::take_forces(SurfacesCloseData& d, ForceData& fi, ForceData& fj_forces, bool opposite) {
  deliver_forces(d.i, d.j, fi.delta_F, fi.delta_torque, fj_forces.delta_F, fj_forces.delta_torque, d.delta, true,
                 opposite);
  fi.reset();
  fj_forces.reset();
  d.has_force_update = false;
}

void FlatJointBond::deliver_unbonded(SurfacesCloseData& d, ForceData& fi, ForceData& fj_forces) {
  if (exact_ && d.has_force_update) take_forces(d, fi, fj_forces, false);
}

// A bond that left its range is forgotten: its contact's handle cleared, the cohesion flag taken
// off, and its entry goes back among the unbonded ones before the next pass of the own loop.
void FlatJointBond::forget_contact(double* history, int* flags) {
  history[offset_] = 0;
  if (flags) *flags &= ~LIGGGHTS::ContactModels::CONTACT_COHESION_MODEL;
  bonds_->mark_stale();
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
      fj::Pair now = j >= 0 ? canonical_pair_ordered(i_first ? i : j, i_first ? j : i) : canonical_pair_ordered(i, i);
      // a ghost's thermal strain is not forwarded yet at this point (the thermal fix does it before
      // the forces): take atom i's for both ends, as for a partner not found
      if (j >= nlocal && i_first) now.e2 = now.e1;
      if (j >= nlocal && !i_first) now.e1 = now.e2;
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

// (finish_step, is_owner_copy, nothing_to_check, canonical_pair_into and
// deliver_forces are in flatjoint_own_loop.cpp, beside the loop that calls them for every bond of
// every step, so that they inline there.)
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
  if (exact_) take_forces(d, fi, fj_forces, true);
  else d.has_force_update = true;  // the pair style delivers them (and shows them to per-contact readers)
  if (s.retire) forget_contact(d.contact_history, d.contact_flags);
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

}  // namespace fjl
