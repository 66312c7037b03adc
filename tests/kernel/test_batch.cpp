// advance_intact (flatjoint_batch.cpp): kBatch intact bonds advanced side by side give, to the
// last bit, the state and forces advance() gives each alone; lanes advance() would take down
// another branch (an element may fail, a large turn per step, a damaged bond) are left untouched.
#include <catch2/catch.hpp>

#include <cstring>
#include <deque>
#include <random>
#include <vector>

#include "flatjoint.h"

using namespace fj;

namespace {

constexpr double R = 1e-3;

Material material(double tensile) {
  Material m;
  m.emod = 78e9;
  m.kratio = 2.0;
  m.tensile = tensile;
  m.cohesion = 3 * tensile;
  m.friction_angle = 30;
  m.friction = 0.5;
  m.radius_multiplier = 1.0;
  m.gap = 0.1 * R;
  return m;
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

bool same_result(const Result& a, const Result& b) {
  return same_bits(a.force1, b.force1) && same_bits(a.force2, b.force2) && same_bits(a.torque1, b.torque1) &&
         same_bits(a.torque2, b.torque2) && same_bits(a.moment2, b.moment2) && same_bits(a.normal_force, b.normal_force) &&
         same_bits(a.gap, b.gap) && same_bits(a.motion, b.motion) && a.new_tension == b.new_tension &&
         a.new_shear == b.new_shear && same_bits(a.released, b.released) && same_bits(a.friction, b.friction) &&
         same_bits(a.stored, b.stored);
}

// puts the batch's default lanes back at the end of a test case
struct RestoreLanes {
  std::string was = batch_lanes();
  ~RestoreLanes() { use_batch_lanes(was); }
};

struct Lane {
  std::vector<double> h;
  Pair p;
  BondParams bp;
};

// A bond between spheres of random radii at a random orientation, moved and spun at random.
struct Scene {
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  Layout layout{2, 8};
  double spin = 10;       // rad/s, scale of the relative spins
  double common_spin = 0; // rad/s, scale of a spin both spheres share (turns the pair)
  double thermal = 0;     // scale of the thermal strains
  std::deque<Material> materials;  // the lanes' (their parameters point at them)
  explicit Scene(unsigned seed) : rng(seed) {}

  Vec3 random_unit() {
    Vec3 v(u(rng), u(rng), u(rng));
    return v.normalized();
  }
  Lane make(double tensile) {
    Lane l;
    l.h.assign(history_size(layout), 0.0);
    l.p.r1 = R * (1 + 0.3 * u(rng));
    l.p.r2 = R * (1 + 0.3 * u(rng));
    l.p.x1 = Vec3(u(rng), u(rng), u(rng)) * 1e-2;
    l.p.x2 = l.p.x1 + (l.p.r1 + l.p.r2 + 2e-5 * u(rng)) * random_unit();
    l.p.e1 = thermal * u(rng);
    l.p.e2 = thermal * u(rng);
    materials.push_back(material(tensile));
    l.bp = make_params(materials.back(), l.p.r1, l.p.r2);
    install(BondView(l.h.data()), layout, l.p, tensile, 3 * tensile);
    return l;
  }
  void move(Lane& l, double dt) {
    const Vec3 common = Vec3(u(rng), u(rng), u(rng)) * common_spin;
    l.p.w1 = common + Vec3(u(rng), u(rng), u(rng)) * spin;
    l.p.w2 = common + Vec3(u(rng), u(rng), u(rng)) * spin;
    l.p.x1 += Vec3(u(rng), u(rng), u(rng)) * 1e-3 * dt;
    l.p.x2 += Vec3(u(rng), u(rng), u(rng)) * 1e-3 * dt;
  }
};

// Steps a batch of lanes both ways; counts the lanes the batch took and checks every lane.
void step_both_ways(Scene& s, std::vector<Lane>& lanes, double dt, long step, int& taken, int& left) {
  const int n = static_cast<int>(lanes.size());
  std::vector<Lane> scalar = lanes;
  std::vector<BondView> views;
  std::vector<Pair> pairs;
  std::vector<BondParams> params;
  for (Lane& l : lanes) {
    views.emplace_back(l.h.data());
    pairs.push_back(l.p);
    params.push_back(l.bp);
  }
  std::vector<Result> out(n);
  const unsigned done = advance_intact(views.data(), pairs.data(), params.data(), n, s.layout, dt, out.data());
  for (int k = 0; k < n; ++k) {
    const std::vector<double> before = scalar[k].h;
    const Result ref = advance(BondView(scalar[k].h.data()), scalar[k].p, scalar[k].bp, s.layout, dt, step);
    if (done & (1u << k)) {
      ++taken;
      CHECK(same_result(out[k], ref));
      CHECK(std::memcmp(lanes[k].h.data(), scalar[k].h.data(), lanes[k].h.size() * sizeof(double)) == 0);
    } else {
      ++left;
      CHECK(std::memcmp(lanes[k].h.data(), before.data(), before.size() * sizeof(double)) == 0);
      lanes[k].h = scalar[k].h;  // carry on from the scalar step
    }
  }
}

void run(Scene& s, int batches, int steps, double tensile, int& taken, int& left) {
  const double dt = 1e-7;
  for (int bt = 0; bt < batches; ++bt) {
    std::vector<Lane> lanes;
    const int n = 1 + bt % kBatch;  // full and partial batches
    for (int k = 0; k < n; ++k) lanes.push_back(s.make(tensile * (k == 1 ? 1e-3 : 1.0)));
    for (int st = 1; st <= steps; ++st) {
      for (Lane& l : lanes) s.move(l, dt);
      step_both_ways(s, lanes, dt, st, taken, left);
    }
  }
}

}  // namespace

TEST_CASE("intact bonds advanced side by side equal advance() to the last bit", "[batch]") {
  const std::string lanes = GENERATE(as<std::string>{}, "avx2", "sse2", "scalar");
  RestoreLanes restore;
  if (!use_batch_lanes(lanes)) return;  // not on this processor or build
  INFO("lanes " << batch_lanes());
  Scene s(12345);
  int taken = 0, left = 0;
  run(s, 200, 20, 6e6, taken, left);  // lane 1 of each batch weak: it fails and is left out
  INFO("lanes taken " << taken << ", left to advance() " << left);
  CHECK(taken > 2 * left);  // the weak lanes (3 in 10) fail and are left
  CHECK(left > 0);
}

TEST_CASE("side by side: thermal strains, large turns and damaged bonds", "[batch]") {
  const std::string lanes = GENERATE(as<std::string>{}, "avx2", "sse2", "scalar");
  RestoreLanes restore;
  if (!use_batch_lanes(lanes)) return;
  SECTION("thermal strains") {
    Scene s(777);
    s.thermal = 1e-3;
    int taken = 0, left = 0;
    run(s, 100, 10, 6e6, taken, left);
    CHECK(taken > 0);
  }
  SECTION("turns of 1e-3 rad or more per step are left to advance()") {
    Scene s(99);
    s.common_spin = 3e4;  // (w1 + w2).n dt / 2 up to 3e-3 rad per step
    int taken = 0, left = 0;
    run(s, 100, 5, 6e6, taken, left);
    CHECK(left > 0);
  }
}

TEST_CASE("bond parameters made side by side equal make_params() to the last bit", "[batch]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (int trial = 0; trial < 1000; ++trial) {
    const int n = 1 + trial % kBatch;
    Material m[kBatch];
    const Material* mp[kBatch];
    double tan_phi[kBatch], r1[kBatch], r2[kBatch];
    for (int l = 0; l < n; ++l) {
      m[l] = material(6e6 * u(rng));
      m[l].emod *= u(rng);
      m[l].kratio *= u(rng);
      m[l].radius_multiplier = u(rng);
      mp[l] = &m[l];
      tan_phi[l] = u(rng);
      r1[l] = R * u(rng);
      r2[l] = R * u(rng);
    }
    BondParams out[kBatch];
    make_params(mp, tan_phi, r1, r2, n, out);
    for (int l = 0; l < n; ++l) {
      const BondParams ref = make_params(m[l], tan_phi[l], r1[l], r2[l]);
      CHECK(std::memcmp(&ref, &out[l], sizeof(BondParams)) == 0);
    }
  }
}
