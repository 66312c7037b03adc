// Visits every bond of this rank once (the owner copy of each pair), with its history.
#pragma once

#include <cmath>

#include "atom.h"
#include "error.h"
#include "fix_flatjoint_bonds.h"
#include "flatjoint_adapter.h"
#include "force.h"
#include "lammps.h"
#include "neigh_list.h"
#include "pair_gran.h"

namespace fjl {

// The adapter of the pair style, or an error naming the command that needs it.
inline FlatJointBond* require_flatjoint(LAMMPS_NS::LAMMPS* lmp, const char* command) {
  FlatJointBond* b = FlatJointBond::of(lmp);
  if (!b || !lmp->force->pair || !lmp->force->pair_match("gran", 0))
    lmp->error->all(FLERR, (std::string(command) +
                            " requires pair_style gran ... cohesion flatjoint to be defined first")
                               .c_str());
  return b;
}

// f(i, j, jj, history) for every entry jj of owned atom i's list in the pair style's neighbour list
// (j owned or ghost), history: the entry's dnum() contact-history values.
template <typename F>
void for_each_list_entry(LAMMPS_NS::PairGran* pg, F f) {
  if (!pg->list || !pg->listgranhistory) return;
  const int dnum = pg->dnum();
  LAMMPS_NS::NeighList* list = pg->list;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int* jlist = list->firstneigh[i];
    double* hist = pg->listgranhistory->firstdouble[i];
    for (int jj = 0; jj < list->numneigh[i]; ++jj) f(i, jlist[jj] & NEIGHMASK, jj, hist + dnum * jj);
  }
}

// f(i, j, jj, bonded, bond) for every entry jj of owned atom i's neighbour list (j owned or ghost),
// with the entry's history; bonded: a flat joint that still counts as one. With newton off a pair
// of two owned atoms is listed once and a pair with a ghost partner once per owned end (on its
// rank, or twice on one rank across a periodic boundary), so an owned atom meets each of its bonds
// once as i, or as an owned j. Bonds whose surfaces are farther apart than the bond range are not
// bonded here: they are fully broken, carry no force, and LIGGGHTS drops their history at the next
// neighbour-list build.
template <typename F>
void for_each_neighbour_entry(LAMMPS_NS::LAMMPS* lmp, const FlatJointBond& bond, F f) {
  LAMMPS_NS::PairGran* pg = static_cast<LAMMPS_NS::PairGran*>(lmp->force->pair);
  if (!pg->list || !pg->listgranhistory || !bond.bonds()) return;
  bond.ensure_rebuilt();
  const fj::BondStore& store = bond.bonds()->store();
  const int off = bond.history_offset();
  for_each_list_entry(pg, [&](int i, int j, int jj, const double* history) {
    const int r = static_cast<int>(history[off]) - 1;
    bool bonded = r >= 0 && r < store.size() && store.bonded(r);
    const fj::ConstBondView b = bonded ? store.view(r) : store.none();
    if (bonded) {
      double** x = lmp->atom->x;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double gap = std::sqrt(dx * dx + dy * dy + dz * dz) - lmp->atom->radius[i] - lmp->atom->radius[j];
      bonded = gap <= bond.range_gap();
    }
    f(i, j, jj, bonded, b);
  });
}

// f(i, j, bond) for every neighbour-list entry of a bonded pair on this rank (for_each_neighbour_entry).
template <typename F>
void for_each_bond_entry(LAMMPS_NS::LAMMPS* lmp, const FlatJointBond& bond, F f) {
  for_each_neighbour_entry(lmp, bond, [&](int i, int j, int, bool bonded, const fj::ConstBondView& b) {
    if (bonded) f(i, j, b);
  });
}

// f(i, j, bond): every bond of this rank once (the owner copy of each pair), i owned, j owned
// or ghost, with its history (read only).
template <typename F>
void for_each_bond(LAMMPS_NS::LAMMPS* lmp, const FlatJointBond& bond, F f) {
  for_each_bond_entry(lmp, bond, [&](int i, int j, const fj::ConstBondView& b) {
    if (bond.is_owner_copy(i, j)) f(i, j, b);
  });
}

}  // namespace fjl
