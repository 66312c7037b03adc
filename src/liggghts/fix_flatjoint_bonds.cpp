#include "fix_flatjoint_bonds.h"

#include "bond_loop.h"

#include <mpi.h>

#include <algorithm>
#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_gran.h"

namespace fjl {

FixFlatJointBonds::FixFlatJointBonds(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 3) error->all(FLERR, "fix flatjoint/bonds is created by cohesion flatjoint; it takes no arguments");
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
}

FixFlatJointBonds::~FixFlatJointBonds() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
}

FixFlatJointBonds* bonds_fix(LAMMPS_NS::LAMMPS* lmp) {
  if (lmp->modify->find_fix(kBondsId) < 0) {
    const char* args[3] = {kBondsId, "all", "flatjoint/bonds"};
    lmp->modify->add_fix(3, const_cast<char**>(args));
  }
  return static_cast<FixFlatJointBonds*>(lmp->modify->fix[lmp->modify->find_fix(kBondsId)]);
}

int FixFlatJointBonds::add_bond(int i, int j) {
  const int r = store_.add(atom->tag[i], atom->tag[j]);
  rows_[i].push_back(r);
  if (j < atom->nlocal) rows_[j].push_back(r);
  return r;
}

namespace {
// the record of a handle seen from owned atom i with partner tag_j, or -1: the record atom i
// brought (exchange, restart), else the handle's if it is that bond's, else the one j brought
int resolve_in(const fj::BondStore& s, double handle, long tag_i, long tag_j) {
  int r = s.arrival(tag_i, tag_j);  // what atom i brought: the history LIGGGHTS gave this entry
  if (r >= 0) return r;
  r = static_cast<int>(handle) - 1;
  if (s.belongs_to(r, tag_i, tag_j)) return r;
  return s.arrival(tag_j, tag_i);
}
}  // namespace

// f(i, j, handle) for every neighbour-list entry with a handle (in the pair loop's order)
template <typename F>
void for_each_handle(LAMMPS_NS::PairGran* pg, int offset, F f) {
  for_each_list_entry(pg, [&](int i, int j, int, double* history) {
    if (history[offset] > 0) f(i, j, history[offset]);
  });
}

void FixFlatJointBonds::rebuild(int offset) {
  rebuilt_at_ = builds_;
  LAMMPS_NS::PairGran* pg = static_cast<LAMMPS_NS::PairGran*>(force->pair);
  if (!pg || !pg->list || !pg->listgranhistory) {
    entries_.clear();
    unbonded_.clear();
    return;
  }
  const int nlocal = atom->nlocal;
  const int* tag = atom->tag;
  // pass 1: each entry's record in the table as it is (entries without one lose their handle)
  std::vector<int> order;
  order.reserve(store_.size());
  long lost = 0, lost_i = 0, lost_j = 0;
  bool in_order = true;
  for_each_handle(pg, offset, [&](int i, int j, double& handle) {
    const int r = resolve_in(store_, handle, tag[i], tag[j]);
    if (r < 0 && !lost++) lost_i = tag[i], lost_j = tag[j];
    if (r < 0 || !store_.bonded(r)) {  // lost, or forgotten (broken and out of range): gone now
      handle = 0;
      return;
    }
    in_order = in_order && r == static_cast<int>(order.size());
    order.push_back(r);
  });
  if (lost)
    error->one(FLERR, ("flatjoint: internal error: the state of " + std::to_string(lost) +
                       " bonds (the first between atoms " + std::to_string(lost_i) + " and " +
                       std::to_string(lost_j) + ") was not found after a neighbour-list build")
                          .c_str());
  // pass 2: the table in this order (kept as it is when it already is; a record met twice, a
  // pair now across a periodic boundary seen from both ends, is carried twice)
  const bool same = in_order && static_cast<int>(order.size()) == store_.size();
  if (same) store_.forget_arrivals();
  else {
    store_.begin_rebuild();
    for (int r : order) store_.carry(r);
    store_.end_rebuild();
  }
  for (int i = 0; i < nlocal; ++i) rows_[i].clear();
  int k = 0;
  for_each_handle(pg, offset, [&](int i, int j, double& handle) {
    handle = k + 1;
    rows_[i].push_back(k);
    if (j < nlocal) rows_[j].push_back(k);
    ++k;
  });
  move_bonded_entries_last(offset);
  update_exchange_size();
}

// A stable partition of each atom's entries (neighbour, contact flags and history moving
// together): unbonded first, in their order, then the bonded ones, in theirs, so that the table's
// order is still that of the whole list.
void FixFlatJointBonds::move_bonded_entries_last(int offset) {
  LAMMPS_NS::PairGran* pg = static_cast<LAMMPS_NS::PairGran*>(force->pair);
  LAMMPS_NS::NeighList* list = pg->list;
  const int dnum = pg->dnum();
  int** flags = pg->listgranhistory->firstneigh;
  double** hist = pg->listgranhistory->firstdouble;
  entries_.assign(store_.size(), Entry{-1, -1, -1});
  unbonded_.assign(list->inum, 0);
  listed_ = 0;
  std::vector<int> neigh, flag;
  std::vector<double> values;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    int* jl = list->firstneigh[i];
    int* fl = flags[i];
    double* h = hist[i];
    const int n = list->numneigh[i];
    listed_ += n;
    neigh.clear();
    flag.clear();
    values.clear();
    int w = 0;
    for (int jj = 0; jj < n; ++jj) {
      double* e = h + static_cast<size_t>(dnum) * jj;
      if (e[offset] > 0) {
        neigh.push_back(jl[jj]);
        flag.push_back(fl[jj]);
        values.insert(values.end(), e, e + dnum);
        continue;
      }
      if (w != jj) {
        jl[w] = jl[jj];
        fl[w] = fl[jj];
        std::copy(e, e + dnum, h + static_cast<size_t>(dnum) * w);
      }
      ++w;
    }
    unbonded_[ii] = w;
    for (size_t k = 0; k < neigh.size(); ++k, ++w) {
      jl[w] = neigh[k];
      fl[w] = flag[k];
      double* e = h + static_cast<size_t>(dnum) * w;
      std::copy(values.begin() + static_cast<long>(k) * dnum, values.begin() + static_cast<long>(k + 1) * dnum, e);
      entries_[static_cast<int>(e[offset]) - 1] = Entry{i, neigh[k] & NEIGHMASK, w};
    }
  }
}

namespace {
long listed_entries(const LAMMPS_NS::NeighList* list) {
  long n = 0;
  for (int ii = 0; ii < list->inum; ++ii) n += list->numneigh[list->ilist[ii]];
  return n;
}
}  // namespace

bool FixFlatJointBonds::stale() const {
  if (rebuilt_at_ != builds_) return true;
  const LAMMPS_NS::PairGran* pg = static_cast<const LAMMPS_NS::PairGran*>(force->pair);
  if (!pg || !pg->list || hidden_) return false;
  return static_cast<int>(unbonded_.size()) != pg->list->inum || listed_entries(pg->list) != listed_;
}

bool FixFlatJointBonds::hide_bonded_entries() {
  LAMMPS_NS::NeighList* list = static_cast<LAMMPS_NS::PairGran*>(force->pair)->list;
  if (hidden_ || !list || stale()) return false;
  full_.resize(list->inum);
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    full_[ii] = list->numneigh[i];
    list->numneigh[i] = unbonded_[ii];
  }
  hidden_ = true;
  return true;
}

void FixFlatJointBonds::show_bonded_entries() {
  if (!hidden_) return;
  LAMMPS_NS::NeighList* list = static_cast<LAMMPS_NS::PairGran*>(force->pair)->list;
  for (int ii = 0; ii < list->inum; ++ii) list->numneigh[list->ilist[ii]] = full_[ii];
  hidden_ = false;
}

int FixFlatJointBonds::packed_atom_size(int i) const {
  int m = 1;
  for (int r : rows_[i])
    if (store_.bonded(r)) m += 1 + store_.packed_size(r);
  return m;
}

void FixFlatJointBonds::update_exchange_size() {
  int most = 0;
  for (int i = 0; i < atom->nlocal; ++i) most = std::max(most, packed_atom_size(i));
  comm->maxexchange_fix = std::max(comm->maxexchange_fix, most);
}

int FixFlatJointBonds::pack_atom(int i, double* buf) const {
  int m = 1, n = 0;
  for (int r : rows_[i]) {
    if (!store_.bonded(r)) continue;
    buf[m++] = static_cast<double>(store_.other_tag(r, atom->tag[i]));
    m += store_.pack(r, buf + m);
    ++n;
  }
  buf[0] = n;
  return m;
}

int FixFlatJointBonds::unpack_atom(int nlocal, const double* buf) {
  rows_[nlocal].clear();
  const int n = static_cast<int>(buf[0]);
  int m = 1;
  for (int k = 0; k < n; ++k) {
    const long partner = static_cast<long>(buf[m++]);
    int used = 0;
    const int r = store_.unpack(atom->tag[nlocal], partner, buf + m, &used);
    m += used;
    rows_[nlocal].push_back(r);
    store_.note_arrival(atom->tag[nlocal], partner, r);
  }
  return m;
}

void FixFlatJointBonds::grow_arrays(int nmax) { rows_.resize(nmax); }

void FixFlatJointBonds::copy_arrays(int i, int j, int) { rows_[j] = rows_[i]; }

int FixFlatJointBonds::pack_exchange(int i, double* buf) { return pack_atom(i, buf); }

int FixFlatJointBonds::unpack_exchange(int nlocal, double* buf) { return unpack_atom(nlocal, buf); }

int FixFlatJointBonds::size_restart(int i) { return 1 + packed_atom_size(i); }

int FixFlatJointBonds::maxsize_restart() {
  int most = 1, all = 1;
  for (int i = 0; i < atom->nlocal; ++i) most = std::max(most, size_restart(i));
  MPI_Allreduce(&most, &all, 1, MPI_INT, MPI_MAX, world);
  return all;
}

int FixFlatJointBonds::pack_restart(int i, double* buf) {
  const int m = 1 + pack_atom(i, buf + 1);
  buf[0] = m;
  return m;
}

void FixFlatJointBonds::unpack_restart(int nlocal, int nth) {
  double** extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  unpack_atom(nlocal, &extra[nlocal][m + 1]);
}

double FixFlatJointBonds::memory_usage() {
  double bytes = store_.bytes() + static_cast<double>(rows_.size()) * sizeof(std::vector<int>);
  for (int i = 0; i < atom->nlocal; ++i) bytes += rows_[i].capacity() * sizeof(int);
  return bytes;
}

}  // namespace fjl
