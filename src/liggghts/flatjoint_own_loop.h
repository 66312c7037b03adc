// The bonds' own loop: in a time step every bond of the table, in its order, outside the pair
// style's loop (which is shown the unbonded entries alone), as that loop would have visited it:
// pairs beyond the contact distance are not visited (FlatJointBond::retire_departed finds them).
// Intact bonds go kBatch at a time through the kernel side by side (bit for bit as one by one);
// each bond is then checked, counted and delivered in the table's order, by the adapter's one
// finish_step, deliver_forces and forget_contact.
#pragma once

#include "flatjoint.h"
#include "fix_flatjoint_bonds.h"
#include "flatjoint_adapter.h"

namespace fjl {

class OwnLoop {
public:
  OwnLoop(FlatJointBond& bond, bool commit, bool computeflag);
  void run();  // every record of the table; marks the table stale if a bond was forgotten

private:
  struct Lane {  // one queued bond: its record, owned atom i, partner j, x_i - x_j
    int rec, i, j;
    double delta[3];
  };
  void visit(int rec);
  void queue(const Lane& l);
  void flush();             // the queued bonds through the kernel side by side, then in order
  void finish_lane(int k);  // a lane the kernel could not finish alone, or whose result needs checks
  void deliver(const Lane& l, const fj::Result& r, bool i_first, bool retire);
  void prefetch_ahead(int rec) const;

  FlatJointBond& b_;
  fj::BondStore& store_;
  const std::vector<FixFlatJointBonds::Entry>& entries_;
  const bool commit_, computeflag_, exact_;
  const double contact_factor2_;  // (contact distance factor)^2: pairs beyond it are not visited
  int filled_ = 0;
  // the queued lanes, side by side as the batch kernel takes them
  Lane lane_[fj::kBatch];
  fj::BondView views_[fj::kBatch];
  fj::Pair pairs_[fj::kBatch];
  const fj::Material* materials_[fj::kBatch];
  double tan_phi_[fj::kBatch], r1_[fj::kBatch], r2_[fj::kBatch];
  fj::BondParams params_[fj::kBatch];
  fj::Result results_[fj::kBatch];
  FlatJointBond::BondStep steps_[fj::kBatch];
};

}  // namespace fjl
