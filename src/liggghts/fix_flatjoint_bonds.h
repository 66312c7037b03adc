// fix flatjoint/bonds: created by "cohesion flatjoint" itself (ID FJ_BONDS). Owns the rank's
// bond table (fj::BondStore: the compact state of every bond) and, per atom, the records of
// its bonds, which it migrates with the atom (exchange) and writes to restart files, the way
// LAMMPS keeps bonds per atom. LIGGGHTS' contact history of a pair holds one value, the
// handle of its record (0: no bond). After each neighbour-list build, rebuild() re-makes the
// table in the pair loop's order from the new list's handles, so a step streams through it,
// and moves each atom's bonded entries behind its unbonded ones: the pair style's loop is then
// shown the unbonded entries alone (hide_bonded_entries) while the adapter walks the bonds in
// its own loop (entries()); every other user of the list sees it whole.
#pragma once

#include <vector>

#include "bond_store.h"
#include "fix.h"

namespace fjl {

constexpr const char* kBondsId = "FJ_BONDS";

class FixFlatJointBonds : public LAMMPS_NS::Fix {
public:
  FixFlatJointBonds(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  ~FixFlatJointBonds() override;
  // a neighbour-list build follows each pre_neighbor (LIGGGHTS 3.8 resets neighbor->ncalls at
  // every run's setup, so it does not tell one list from the next); a minimizer's rebuild is
  // preceded by min_pre_exchange only (Min::energy_force)
  int setmask() override {
    return LAMMPS_NS::FixConst::PRE_NEIGHBOR | LAMMPS_NS::FixConst::MIN_PRE_NEIGHBOR |
           LAMMPS_NS::FixConst::MIN_PRE_EXCHANGE;
  }
  void setup_pre_neighbor() override { ++builds_; }
  void pre_neighbor() override { ++builds_; }
  void min_setup_pre_neighbor() override { ++builds_; }
  void min_pre_neighbor() override { ++builds_; }
  void min_pre_exchange() override { ++builds_; }
  // neighbour-list builds so far (the count rebuilt_at() compares with)
  long builds() const { return builds_; }
  // whether the table is not of the pair style's current list: a build since the last rebuild,
  // or a list whose size differs from the one it was made for (a build without pre_neighbor)
  bool stale() const;

  fj::BondStore& store() { return store_; }
  const fj::BondStore& store() const { return store_; }
  // records of owned atom i's bonds (one per neighbour entry of i or of an owned partner)
  const std::vector<int>& records_of(int i) const { return rows_[i]; }
  // a new bond of owned atom i with atom j (owned or ghost) at this neighbour entry
  int add_bond(int i, int j);
  // Re-makes the table in the order of the pair style's neighbour list (history value `offset`
  // of an entry is its handle) and rewrites the handles; records nobody refers to are dropped.
  // An entry whose record cannot be found stops the run (an internal error).
  void rebuild(int offset);
  // neighbour-list builds seen by the last rebuild
  long rebuilt_at() const { return rebuilt_at_; }
  // the next rebuild check re-makes the table without a new list (a bond was forgotten)
  void mark_stale() { rebuilt_at_ = -1; }

  // The neighbour entry of each record since the last rebuild: owned atom i, partner j (owned or
  // ghost) and its position jj in i's list (behind i's unbonded entries).
  struct Entry {
    int i, j, jj;
  };
  const std::vector<Entry>& entries() const { return entries_; }
  // For the pair style's loop: each atom's neighbour count lowered to its unbonded entries, and
  // back. Between the two, nothing but that loop may read the list.
  bool hide_bonded_entries();  // false (nothing hidden): the table is not of this list
  void show_bonded_entries();
  // bytes per rank of the table and the per-atom lists
  double memory_usage() override;

  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int) override;
  void set_arrays(int i) override { rows_[i].clear(); }
  int pack_exchange(int i, double* buf) override;
  int unpack_exchange(int nlocal, double* buf) override;
  int pack_restart(int i, double* buf) override;
  void unpack_restart(int nlocal, int nth) override;
  int size_restart(int i) override;
  int maxsize_restart() override;
  // what an atom's bonds need in an exchange buffer (after bonds were added)
  void update_exchange_size();

private:
  int pack_atom(int i, double* buf) const;       // [n, (partner tag, record)...]
  int unpack_atom(int nlocal, const double* buf);
  int packed_atom_size(int i) const;

  void move_bonded_entries_last(int offset);

  fj::BondStore store_;
  std::vector<Entry> entries_;   // per record
  std::vector<int> unbonded_;    // per list position ii: atom ilist[ii]'s unbonded entries
  std::vector<int> full_;        // per ii: its whole count while hidden
  long listed_ = -1;             // entries of the list the table was made for
  bool hidden_ = false;
  std::vector<std::vector<int>> rows_;  // per local atom: records of its bonds
  long rebuilt_at_ = -1;
  long builds_ = 0;
};

// The bonds fix of this LAMMPS instance (created if missing).
FixFlatJointBonds* bonds_fix(LAMMPS_NS::LAMMPS* lmp);

}  // namespace fjl
