#include "flatjoint_own_loop.h"

#include <cmath>

#include "contact_model_constants.h"

#include "atom.h"
#include "fix_flatjoint_bonds.h"
#include "fix_flatjoint_thermal.h"
#include "flatjoint_messages.h"
#include "update.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_gran.h"
#include "update.h"

namespace fjl {

// ---- the adapter's members of the hot path, defined here so that the own loop inlines them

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

// Whether finish_step would do nothing for this intact bond's result but pass it on: not a set-up
// pass, no jump beyond kBlowUpFraction of the range, within the range, finite (the own loop's
// fast path; an intact bond has no failure to count and no snap-back).
bool FlatJointBond::nothing_to_check(const fj::Result& r) const {
  return !setup_pass_ && !(r.motion > kBlowUpFraction * range_gap_) && !(r.gap > range_gap_) &&
         std::isfinite(r.force2.squaredNorm() + r.torque1.squaredNorm() + r.torque2.squaredNorm());
}

// Forces f_i, t_i on owned atom i and f_j, t_j on j (opposite: f_j = -f_i exactly, a bond), as the
// pair style would deliver them: the virial tallied; with computeflag, into the exact sums or onto
// the atoms, j's share only when j is owned. The one delivery of the pair loop and the own loop.
void FlatJointBond::deliver_forces(int i, int j, const double* fi, const double* ti, const double* fj,
                                   const double* tj, const double* delta, bool computeflag, bool opposite) {
  PairGran* pg = pair_;
  const int nlocal = atom->nlocal;
  if (pg->evflag) pg->ev_tally_xyz(i, j, nlocal, 0, 0.0, 0.0, fi[0], fi[1], fi[2], delta[0], delta[1], delta[2]);
  if (!computeflag) return;
  const double relax_i = pg->relax(i), relax_j = j < nlocal ? pg->relax(j) : 1.0;
  if (exact_ && opposite && j < nlocal && relax_i == 1.0 && relax_j == 1.0) {
    if (!sums_.add_pair(i, j, fi, ti, tj)) non_finite(i, j);
    return;
  }
  auto add = [&](int a, const double* f0, const double* t0, double relax) {
    double f[3], t[3];
    for (int c = 0; c < 3; ++c) {
      f[c] = relax * f0[c];
      t[c] = relax * t0[c];
    }
    if (exact_) return sums_.add(a, f, t);
    for (int c = 0; c < 3; ++c) {
      atom->f[a][c] += f[c];
      atom->torque[a][c] += t[c];
    }
    return true;
  };
  if (!add(i, fi, ti, relax_i) || (j < nlocal && !add(j, fj, tj, relax_j))) non_finite(i, j);
}

bool FlatJointBond::is_owner_copy(int i, int j) const {
  // newton off: a pair with a ghost partner is computed on two ranks (or twice across a
  // periodic boundary); the copy whose owned atom has the lower tag is the one that counts
  return j < atom->nlocal || atom->tag[i] < atom->tag[j];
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

// ---- the own loop

namespace {
const fj::BondView kUnset(nullptr, nullptr);
constexpr int kAhead = 8;  // the atoms of the bond this many records ahead are fetched now
}  // namespace

OwnLoop::OwnLoop(FlatJointBond& bond, bool commit, bool computeflag)
    : b_(bond),
      store_(bond.bonds_->store()),
      entries_(bond.bonds_->entries()),
      commit_(commit),
      computeflag_(computeflag),
      exact_(bond.exact_),
      contact_factor2_(bond.neighbor->contactDistanceFactor * bond.neighbor->contactDistanceFactor),
      views_{kUnset, kUnset, kUnset, kUnset} {
  static_assert(fj::kBatch == 4, "one initialiser per lane");
}

void OwnLoop::run() {
  const int n = store_.size();
  for (int rec = 0; rec < n; ++rec) visit(rec);
  if (filled_ > 0) flush();
}

void OwnLoop::prefetch_ahead(int rec) const {
  store_.prefetch(rec + 1);
  if (rec + kAhead >= store_.size() || entries_[rec + kAhead].i < 0) return;
  const FixFlatJointBonds::Entry& ahead = entries_[rec + kAhead];
  __builtin_prefetch(b_.atom->x[ahead.j]);
  __builtin_prefetch(b_.atom->omega[ahead.j]);
  __builtin_prefetch(b_.atom->x[ahead.i]);
  __builtin_prefetch(b_.atom->omega[ahead.i]);
  if (exact_) b_.sums_.prefetch(ahead.j);
}

// One record: not a bond, beyond the contact distance (not visited), evaluated alone (set-up and
// output passes), or queued into a lane (time steps).
void OwnLoop::visit(int rec) {
  prefetch_ahead(rec);
  if (!store_.bonded(rec)) return;
  const FixFlatJointBonds::Entry& e = entries_[rec];
  double** x = b_.atom->x;
  const Lane l{rec, e.i, e.j, {x[e.i][0] - x[e.j][0], x[e.i][1] - x[e.j][1], x[e.i][2] - x[e.j][2]}};
  const double rsq = l.delta[0] * l.delta[0] + l.delta[1] * l.delta[1] + l.delta[2] * l.delta[2];
  const double radsum = b_.atom->radius[e.i] + b_.atom->radius[e.j];
  if (rsq >= contact_factor2_ * radsum * radsum) return;
  if (commit_) return queue(l);
  const FlatJointBond::BondStep s = b_.step_bond(rec, l.i, l.j, false);
  deliver(l, s.r, s.i_first, s.retire);
}

void OwnLoop::queue(const Lane& l) {
  const int k = filled_;
  FlatJointBond::BondStep& s = steps_[k];
  s.retire = false;
  s.i_first = b_.atom->tag[l.i] < b_.atom->tag[l.j];
  b_.canonical_pair_into(s.i_first ? l.i : l.j, s.i_first ? l.j : l.i, pairs_[k]);
  const Law& law = b_.deck_.laws.at(b_.atom->type[l.i], b_.atom->type[l.j]);
  materials_[k] = &law.m;
  tan_phi_[k] = law.tan_phi;
  r1_[k] = pairs_[k].r1;
  r2_[k] = pairs_[k].r2;
  views_[k] = store_.view(l.rec);
  lane_[k] = l;
  if (++filled_ == fj::kBatch) flush();
}

void OwnLoop::flush() {
  fj::make_params(materials_, tan_phi_, r1_, r2_, filled_, params_);
  const unsigned done = fj::advance_intact(views_, pairs_, params_, filled_, b_.layout_, b_.update->dt, results_);
  for (int k = 0; k < filled_; ++k) {
    FlatJointBond::BondStep& s = steps_[k];
    const bool intact = (done >> k) & 1u;
    if (intact && b_.nothing_to_check(results_[k])) {
      deliver(lane_[k], results_[k], s.i_first, false);
      continue;
    }
    if (intact) s.r = results_[k];
    else  // (a view of its own now: an earlier lane's first failure may have moved the shear blocks)
      s.r = fj::advance(store_.view(lane_[k].rec), pairs_[k], params_[k], b_.layout_, b_.update->dt,
                        static_cast<long>(b_.update->ntimestep));
    finish_lane(k);
  }
  filled_ = 0;
}

void OwnLoop::finish_lane(int k) {
  b_.finish_step(lane_[k].rec, lane_[k].i, lane_[k].j, true, pairs_[k], params_[k], steps_[k]);
  const FlatJointBond::BondStep& s = steps_[k];
  deliver(lane_[k], s.r, s.i_first, s.retire);
}

void OwnLoop::deliver(const Lane& l, const fj::Result& r, bool i_first, bool retire) {
  const fj::Vec3& fi = i_first ? r.force1 : r.force2;
  const fj::Vec3& ti = i_first ? r.torque1 : r.torque2;
  const fj::Vec3& tj = i_first ? r.torque2 : r.torque1;
  const double fj[3] = {-fi[0], -fi[1], -fi[2]};  // f_j = -f_i exactly
  b_.deliver_forces(l.i, l.j, fi.data(), ti.data(), fj, tj.data(), l.delta, computeflag_, true);
  if (!retire) return;
  LAMMPS_NS::PairGran* pg = static_cast<LAMMPS_NS::PairGran*>(b_.force->pair);
  const FixFlatJointBonds::Entry& e = entries_[l.rec];
  b_.forget_contact(&pg->listgranhistory->firstdouble[e.i][pg->dnum() * e.jj],
                    &pg->listgranhistory->firstneigh[e.i][e.jj]);
}

}  // namespace fjl
