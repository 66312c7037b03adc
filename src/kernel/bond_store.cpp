#include "bond_store.h"

#include <algorithm>

namespace fj {

const double* BondStore::zeros() {
  static const double z[5 * Layout::kMaxElements] = {};
  return z;
}

int BondStore::add(long a, long b) {
  const int r = size();
  core_.resize(core_.size() + kCore, 0.0);
  tags_.push_back(static_cast<int>(lower(a, b)));
  tags_.push_back(static_cast<int>(upper(a, b)));
  block_.push_back(-1);
  return r;
}

void BondStore::give_block(int r, const double* from) {
  block_[r] = static_cast<int>(shears_.size());
  shears_.insert(shears_.end(), from, from + shear_doubles_);
}

int BondStore::pack(int r, double* buf) const {
  const bool has = block_of(r) >= 0;
  buf[0] = has ? shear_doubles_ : 0;
  std::copy(core(r), core(r) + kCore, buf + 1);
  if (has) std::copy(&shears_[block_of(r)], &shears_[block_of(r)] + shear_doubles_, buf + 1 + kCore);
  return packed_size(r);
}

int BondStore::unpack(long a, long b, const double* buf, int* used) {
  const int r = add(a, b);
  std::copy(buf + 1, buf + 1 + kCore, core(r));
  const int n = static_cast<int>(buf[0]);
  if (n > 0) {  // written with this layout's element count (the ledger refuses another layout)
    block_[r] = static_cast<int>(shears_.size());
    shears_.insert(shears_.end(), buf + 1 + kCore, buf + 1 + kCore + n);
  }
  *used = 1 + kCore + n;
  return r;
}

void BondStore::begin_rebuild() {
  std::unique_ptr<BondStore> prev(new BondStore(std::move(*this)));
  *this = BondStore();
  old_ = std::move(prev);
  shear_doubles_ = old_->shear_doubles_;
  // keep the capacity a steady state needs, without a reallocation per carried record
  core_.reserve(old_->core_.size());
  tags_.reserve(old_->tags_.size());
  block_.reserve(old_->block_.size());
  shears_.reserve(old_->shears_.size());
}

int BondStore::carry(int old_r) {
  const int r = add(old_->tags_[2 * old_r], old_->tags_[2 * old_r + 1]);
  std::copy(old_->core(old_r), old_->core(old_r) + kCore, core(r));
  if (old_->block_of(old_r) >= 0) give_block(r, &old_->shears_[old_->block_of(old_r)]);
  return r;
}

void BondStore::end_rebuild() {
  old_.reset();
  arrivals_.clear();
}

void BondStore::reserve_more(int n) {
  core_.reserve(core_.size() + static_cast<size_t>(n) * kCore);
  tags_.reserve(tags_.size() + 2 * static_cast<size_t>(n));
  block_.reserve(block_.size() + static_cast<size_t>(n));
}

double BondStore::bytes() const {
  return static_cast<double>(core_.capacity() * sizeof(double) + tags_.capacity() * sizeof(int) +
                             block_.capacity() * sizeof(int) + shears_.capacity() * sizeof(double)) +
         arrivals_.size() * 32.0;
}

}  // namespace fj
