// The bond table (bond_store.h): a bond kept in it evolves bit for bit as one kept contiguously
// (shear block given at the first failure), and packing, arrivals and rebuilds keep every state.
#include <catch2/catch.hpp>

#include <cstring>
#include <vector>

#include "bond_store.h"
#include "flatjoint.h"

using namespace fj;

namespace {

constexpr double R = 1e-3;

Material weak() {
  Material m;
  m.emod = 78e9;
  m.kratio = 2.0;
  m.tensile = 6e6;
  m.cohesion = 20e6;
  m.friction_angle = 30;
  m.friction = 0.5;
  m.radius_multiplier = 1.0;
  m.gap = 0.1 * R;
  return m;
}

// a pair pulled apart and sheared: elements fail one by one over the steps
Pair pair_at(int step) {
  Pair p;
  p.x1 = Vec3::Zero();
  p.x2 = Vec3(2 * R + 2e-9 * step, 1e-9 * step, 0.3e-9 * step);
  p.w1 = Vec3(0, 0, 1e-3);
  p.w2 = Vec3(2e-3, 0, 0);
  p.r1 = p.r2 = R;
  return p;
}

std::vector<double> contiguous(ConstBondView b, const Layout& l) {
  std::vector<double> out(history_size(l));
  b.copy_to(out.data(), l);
  return out;
}

}  // namespace

TEST_CASE("a bond in the table evolves bit for bit as a contiguous one", "[store]") {
  const Layout layout(2, 8);
  const Material m = weak();
  const BondParams bp = make_params(m, R, R);
  std::vector<double> h(history_size(layout), 0.0);
  BondStore store;
  store.set_elements(layout.size());
  const int filler = store.add(3, 4);  // another record before it
  const int r = store.add(7, 5);
  install(BondView(h.data()), layout, pair_at(0), 6e6, 20e6);
  install(store.view(r), layout, pair_at(0), 6e6, 20e6);
  CHECK(store.damaged() == 0);
  int failed_at = -1;
  for (int s = 1; s <= 400; ++s) {
    const Result a = advance(BondView(h.data()), pair_at(s), bp, layout, 1e-7, s);
    const Result b = advance(store.view(r), pair_at(s), bp, layout, 1e-7, s);
    store.keep_shears(r);
    REQUIRE(std::memcmp(&a.force2, &b.force2, sizeof a.force2) == 0);
    REQUIRE(std::memcmp(&a.torque1, &b.torque1, sizeof a.torque1) == 0);
    REQUIRE(contiguous(store.view(r), layout) == h);
    if (failed_at < 0 && !ConstBondView(h.data()).intact()) failed_at = s;
  }
  REQUIRE(failed_at > 1);                // intact for a while: no shear block then
  CHECK(store.damaged() == 1);           // one block, for the damaged bond only
  CHECK(!store.view(filler).bonded());   // the other record untouched
  CHECK(store.belongs_to(r, 5, 7));
  CHECK(store.belongs_to(r, 7, 5));
  CHECK(store.other_tag(r, 5) == 7);
}

TEST_CASE("packing, arrivals and a rebuild keep every state", "[store]") {
  const Layout layout(1, 4);
  const Material m = weak();
  const BondParams bp = make_params(m, R, R);
  BondStore a;
  a.set_elements(layout.size());
  const int intact = a.add(1, 2), damaged = a.add(2, 3), dropped = a.add(3, 4);
  for (int r : {intact, damaged, dropped}) install(a.view(r), layout, pair_at(0), 6e6, 20e6);
  for (int s = 1; s <= 300; ++s) {
    advance(a.view(damaged), pair_at(s), bp, layout, 1e-7, s);
    a.keep_shears(damaged);
  }
  REQUIRE(!a.view(damaged).intact());
  REQUIRE(a.view(intact).intact());

  // packed and unpacked into another rank's table (an atom that moved)
  std::vector<double> buf(2 * (1 + BondStore::kCore + 2 * layout.size()));
  const int n1 = a.pack(intact, buf.data());
  const int n2 = a.pack(damaged, buf.data() + n1);
  CHECK(n1 == 1 + BondStore::kCore);
  CHECK(n2 == 1 + BondStore::kCore + 2 * layout.size());
  BondStore b;
  b.set_elements(layout.size());
  int used1 = 0, used2 = 0;
  const int r1 = b.unpack(2, 1, buf.data(), &used1);
  const int r2 = b.unpack(2, 3, buf.data() + used1, &used2);
  CHECK(used1 == n1);
  CHECK(used2 == n2);
  CHECK(contiguous(b.view(r1), layout) == contiguous(a.view(intact), layout));
  CHECK(contiguous(b.view(r2), layout) == contiguous(a.view(damaged), layout));
  b.note_arrival(2, 3, r2);
  CHECK(b.arrival(2, 3) == r2);
  CHECK(b.arrival(3, 2) == -1);

  // rebuild in another order: the damaged one first, met twice (both ends of a periodic
  // pair), the intact one once; the arrival list is spent
  const std::vector<double> want_d = contiguous(b.view(r2), layout), want_i = contiguous(b.view(r1), layout);
  b.begin_rebuild();
  CHECK(b.old().arrival(2, 3) == r2);
  const int n_d1 = b.carry(r2), n_d2 = b.carry(r2), n_i = b.carry(r1);
  b.end_rebuild();
  CHECK(b.size() == 3);
  CHECK(b.damaged() == 2);
  CHECK(contiguous(b.view(n_d1), layout) == want_d);
  CHECK(contiguous(b.view(n_d2), layout) == want_d);
  CHECK(contiguous(b.view(n_i), layout) == want_i);
  CHECK(b.belongs_to(n_i, 1, 2));
  CHECK(b.arrival(2, 3) == -1);
  // the copies are independent states
  advance(b.view(n_d1), pair_at(301), bp, layout, 1e-7, 301);
  CHECK(contiguous(b.view(n_d2), layout) == want_d);
}
