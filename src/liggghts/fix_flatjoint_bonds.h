// fix flatjoint/bonds: created by "cohesion flatjoint" itself (ID FJ_BONDS). Owns the rank's
// bond table (fj::BondStore: the compact state of every bond) and, per atom, the records of
// its bonds, which it migrates with the atom (exchange) and writes to restart files, the way
// LAMMPS keeps bonds per atom. LIGGGHTS' contact history of a pair holds one value, the
// handle of its record (0: no bond). After each neighbour-list build, rebuild() re-makes the
// table in the pair loop's order from the new list's handles, so a step streams through it.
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
  int setmask() override { return 0; }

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

  fj::BondStore store_;
  std::vector<std::vector<int>> rows_;  // per local atom: records of its bonds
  long rebuilt_at_ = -1;
};

// The bonds fix of this LAMMPS instance (created if missing).
FixFlatJointBonds* bonds_fix(LAMMPS_NS::LAMMPS* lmp);

}  // namespace fjl
