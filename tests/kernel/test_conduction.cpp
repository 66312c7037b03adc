// Heat conduction through a flat joint (src/kernel/conduction.h): conducting area by element
// state, conductance and the stable explicit increment.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "conduction.h"
#include "flatjoint.h"

using namespace fj;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double R = 1e-3;

struct Bond {
  Layout layout{2, 8};
  std::vector<double> h = std::vector<double>(history_size(Layout(2, 8)), 0.0);
  Pair p{Vec3::Zero(), Vec3(2 * R, 0, 0), Vec3::Zero(), Vec3::Zero(), R, R};
  BondParams bp{4e13, 2e13, R, std::tan(30 * kPi / 180), 0.5};
  Bond() { install(BondView(h.data()), layout, p, 1e7, 1e7); }
  ConstBondView view() const { return ConstBondView(h.data()); }
  // bends the bond about t1 until its outer elements on one side fail in tension
  void fail_one_side() {
    p.w2 = Vec3(0, 40.0, 0);
    for (int s = 0; s < 4000 && view().intact(); ++s) advance(BondView(h.data()), p, bp, layout, 1e-8, s);
    p.w2.setZero();
  }
};

}  // namespace

TEST_CASE("conduction: an intact bond conducts through its whole disc, k pi R_b^2 / L", "[conduction]") {
  Bond b;
  CHECK(conducting_area(b.view(), b.p, b.bp, b.layout, 0.0) == Approx(kPi * R * R).epsilon(1e-14));
  CHECK(bond_conductance(10.0, kPi * R * R, 2 * R) == Approx(10.0 * kPi * R / 2).epsilon(1e-15));
}

TEST_CASE("conduction: failed elements conduct nothing while open, crack x intact while closed", "[conduction]") {
  Bond b;
  b.fail_one_side();
  REQUIRE(!b.view().intact());
  const std::uint32_t failed = b.view().tension_mask() | b.view().shear_mask();
  double intact = 0, broken = 0;
  for (int e = 0; e < b.layout.size(); ++e) ((failed >> e) & 1u ? broken : intact) += b.layout[e].area * R * R;
  REQUIRE(broken > 0);
  // pulled apart: every failed face is open, whatever the crack factor
  Pair open = b.p;
  open.x2.x() += 1e-7;
  CHECK(conducting_area(b.view(), open, b.bp, b.layout, 1.0) == Approx(intact).epsilon(1e-12));
  // pushed together: the failed faces close and pass crack x their area
  Pair shut = b.p;
  shut.x2.x() -= 1e-6;
  CHECK(conducting_area(b.view(), shut, b.bp, b.layout, 0.0) == Approx(intact).epsilon(1e-12));
  CHECK(conducting_area(b.view(), shut, b.bp, b.layout, 0.25) == Approx(intact + 0.25 * broken).epsilon(1e-12));
  CHECK(conducting_area(b.view(), shut, b.bp, b.layout, 1.0) == Approx(kPi * R * R).epsilon(1e-12));
}

TEST_CASE("conduction: the stable explicit increment is C over the sphere's total conductance", "[conduction]") {
  // a sphere of capacity C tied to a bath by g: T_{n+1} - T_b = (1 - dt g / C)(T_n - T_b), stable
  // (|1 - dt g / C| <= 1) up to 2 C / g; the network bound C / g keeps every sphere within it
  const double c = 8.4e-3, g = 0.0314;
  const double dt = stable_thermal_increment(c, g);
  CHECK(dt == Approx(c / g));
  CHECK(std::fabs(1 - 2 * dt * g / c) <= 1.0 + 1e-15);  // a two-sphere mode at the bound: factor -1
  CHECK(stable_thermal_increment(c, 0.0) == 0.0);      // an isolated sphere does not limit it
}

TEST_CASE("conduction: a softening element conducts over its undamaged share, and as a crack over D", "[conduction][softening]") {
  Material m;
  m.emod = 78e9, m.kratio = 2, m.tensile = 6e6, m.cohesion = 12e6, m.friction_angle = 30, m.friction = 0.5;
  m.fracture_energy = 5, m.shear_fracture_energy = 25;
  const Layout layout(2, 8);
  const BondParams bp = make_params(m, R, R);
  std::vector<double> h(history_size(layout, true), 0.0);
  Pair p{Vec3::Zero(), Vec3(2 * R, 0, 0), Vec3::Zero(), Vec3::Zero(), R, R};
  install(BondView(h.data()), layout, p, m.tensile, m.cohesion);
  const ConstBondView b(h.data());
  // pulled to twice the onset opening t L / E* and bent a little: every element softening, not separated
  const double u0 = m.tensile * 2 * R / m.emod;
  for (int s = 1; s <= 200; ++s) {
    p.x2.x() = 2 * R + 2 * u0 * s / 200;
    p.w2 = Vec3(0, s <= 100 ? 2.0 : 0.0, 0);
    advance(BondView(h.data()), p, bp, layout, 1e-8, s);
  }
  const std::uint32_t softening = b.tension_mask() & b.shear_mask();
  REQUIRE(softening == (1u << layout.size()) - 1);
  double undamaged = 0, damaged = 0, spread = 0;
  for (int e = 0; e < layout.size(); ++e) {
    const double d = b.damage(e, layout.size());
    REQUIRE(d > 0);
    REQUIRE(d < 1);
    undamaged += (1 - d) * layout[e].area * R * R;
    damaged += d * layout[e].area * R * R;
    spread = std::max(spread, std::fabs(d - b.damage(0, layout.size())));
  }
  CHECK(spread > 1e-3);  // (the bending made the damages differ across the disc)
  // open: the damaged share conducts nothing, whatever the crack factor
  CHECK(conducting_area(b, p, bp, layout, 1.0) == Approx(undamaged).epsilon(1e-12));
  // pushed shut: the damaged share passes crack x its area
  Pair shut = p;
  shut.x2.x() = 2 * R - 1e-6;
  CHECK(conducting_area(b, shut, bp, layout, 0.0) == Approx(undamaged).epsilon(1e-12));
  CHECK(conducting_area(b, shut, bp, layout, 0.25) == Approx(undamaged + 0.25 * damaged).epsilon(1e-12));
  CHECK(conducting_area(b, shut, bp, layout, 1.0) == Approx(kPi * R * R).epsilon(1e-12));
}
