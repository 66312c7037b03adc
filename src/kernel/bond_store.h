// The add-on's bond table: every bond state of one rank, compact (plain C++, no LIGGGHTS types).
//
// A record is a bond's core state (slot::kCore doubles) and the tags of its two atoms; a bond
// with a damaged element also gets an element block (bond_state.h: 2 x elements shear forces, 5 x
// elements with softening; an intact bond none: its shears follow from the slip). LIGGGHTS' contact history keeps only a handle (record + 1)
// per neighbour entry; the LIGGGHTS side (fix_flatjoint_bonds) migrates records with their
// atoms and writes them to restart files, and after every neighbour-list build re-makes the
// table in the order the pair loop visits it (rebuild), which also drops what nobody refers
// to. Records that arrived with an atom (exchange, restart) are found by their tags until then.
#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "bond_state.h"

namespace fj {

class BondStore {
public:
  static constexpr int kCore = slot::kCore;

  // block doubles per damaged bond: 2 x the layout's elements, 5 x with softening (bond_state.h; set
  // before the first record)
  void set_elements(int n_elements, bool softening = false) { shear_doubles_ = (softening ? 5 : 2) * n_elements; }
  int shear_doubles() const { return shear_doubles_; }

  int size() const { return static_cast<int>(tags_.size() / 2); }
  int damaged() const { return static_cast<int>(shears_.size()) / (shear_doubles_ > 0 ? shear_doubles_ : 1); }
  // a new zeroed record for the bond of atoms tagged a and b (either order)
  int add(long a, long b);
  bool belongs_to(int r, long a, long b) const {
    return r >= 0 && r < size() && tags_[2 * r] == lower(a, b) && tags_[2 * r + 1] == upper(a, b);
  }
  long other_tag(int r, long a) const { return tags_[2 * r] == a ? tags_[2 * r + 1] : tags_[2 * r]; }
  bool bonded(int r) const { return ConstBondView(core(r), zeros()).bonded(); }

  // The state of record r. A writable view of a record without a shear block writes its
  // shears to a scratch block: call keep_shears(r) after a step that may fail an element.
  BondView view(int r) { return BondView(core(r), block_of(r) >= 0 ? &shears_[block_of(r)] : scratch_); }
  ConstBondView view(int r) const {
    return ConstBondView(&core_[static_cast<size_t>(r) * kCore], block_of(r) >= 0 ? &shears_[block_of(r)] : zeros());
  }
  void prefetch(int r) const {
    if (r >= size()) return;
    const double* c = core_.data() + static_cast<size_t>(r) * kCore;
    __builtin_prefetch(c);
    __builtin_prefetch(c + 8);
    __builtin_prefetch(c + 16);
  }
  // a never-bonded state (all zeros) for entries without a record
  ConstBondView none() const { return ConstBondView(zeros(), zeros()); }
  // gives record r a shear block (from the scratch) once it has a failed element
  void keep_shears(int r) {
    if (block_of(r) < 0 && !ConstBondView(core(r), zeros()).intact()) give_block(r, scratch_);
  }

  // ---- packing (exchange, restart): [block length (0: none), core, block]
  int packed_size(int r) const { return 1 + kCore + (block_of(r) >= 0 ? shear_doubles_ : 0); }
  int pack(int r, double* buf) const;
  // a record of the bond of atoms a and b from buf; *used: doubles read
  int unpack(long a, long b, const double* buf, int* used);

  // ---- records that arrived with an atom: found by (atom, partner) until the next rebuild
  void note_arrival(long atom, long partner, int r) { arrivals_[key(atom, partner)] = r; }
  int arrival(long atom, long partner) const {
    auto it = arrivals_.find(key(atom, partner));
    return it == arrivals_.end() ? -1 : it->second;
  }

  // ---- rebuild in visiting order: begin_rebuild(); carry(old record) for each visit, in order;
  // end_rebuild(). Between them the old records are read through old().
  void begin_rebuild();
  int carry(int old_r);  // a copy of old record old_r (with its block) as the next new record
  const BondStore& old() const { return *old_; }
  void end_rebuild();
  void forget_arrivals() { arrivals_.clear(); }
  // room for n more records (before an installation: no growth by doubling, no copy)
  void reserve_more(int n);

  double bytes() const;  // memory held (capacity)

private:
  static long lower(long a, long b) { return a < b ? a : b; }
  static long upper(long a, long b) { return a < b ? b : a; }
  static std::uint64_t key(long a, long b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  }
  static const double* zeros();
  double* core(int r) { return &core_[static_cast<size_t>(r) * kCore]; }
  const double* core(int r) const { return &core_[static_cast<size_t>(r) * kCore]; }
  int block_of(int r) const { return block_[r]; }
  void give_block(int r, const double* from);

  int shear_doubles_ = 2 * Layout::kMaxElements;
  std::vector<double> core_;   // kCore per record
  std::vector<int> tags_;      // (lower, upper) per record
  std::vector<int> block_;     // offset of the record's shear block in shears_, or -1
  std::vector<double> shears_;
  std::unordered_map<std::uint64_t, int> arrivals_;
  std::unique_ptr<BondStore> old_;  // during a rebuild
  double scratch_[5 * Layout::kMaxElements] = {};
};

}  // namespace fj
