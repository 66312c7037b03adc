// A regular simple-cubic bonded lattice in uniaxial tension reproduces the lattice's closed-form
// Young's modulus E = k_n A / a = pi E* / 4 within 2 % (issue 4; docs/cohesion_flatjoint.md, deformability).
#include <catch2/catch.hpp>

#include "sim.h"

TEST_CASE("simple-cubic lattice in tension: E = pi E*/4", "[lattice][deck]") {
  Sim s;
  s.deck("lattice_sc.in");
  const double sigma = s.equal("v_sigma"), eps = s.equal("v_eps");
  const double expected = 3.14159265358979323846 * 78e9 / 4;
  INFO("sigma " << sigma << " Pa, strain " << eps << ", E " << sigma / eps << " Pa, closed form " << expected);
  REQUIRE(eps > 0);
  CHECK(sigma / eps == Approx(expected).epsilon(0.02));
}
