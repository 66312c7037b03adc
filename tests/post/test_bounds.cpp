// Voigt, Reuss and Hashin-Shtrikman bounds (post/lib/bounds.h) against known values.
#include <catch2/catch.hpp>

#include "bounds.h"

using fj::post::composite_bounds;
using fj::post::from_youngs_poisson;
using fj::post::Moduli;

namespace {
const Moduli glass = from_youngs_poisson(78e9, 0.206);     // seed Table 2, matrix
const Moduli alumina = from_youngs_poisson(340e9, 0.240);  // seed Table 2, inclusions
}  // namespace

TEST_CASE("E and nu round trip through K and G", "[bounds]") {
  CHECK(glass.K == Approx(44.217687074829926e9).epsilon(1e-12));
  CHECK(glass.G == Approx(32.338308457711445e9).epsilon(1e-12));
  CHECK(fj::post::youngs(glass) == Approx(78e9).epsilon(1e-12));
  CHECK(fj::post::poisson(glass) == Approx(0.206).epsilon(1e-12));
}

TEST_CASE("glass / 30 % alumina: HS bounds of the seed's model material", "[bounds]") {
  // reference values from docs/formulas.md's HS formulas evaluated independently (double precision)
  const auto b = composite_bounds(glass, alumina, 0.3);
  CHECK(fj::post::youngs(b.hs_lower) == Approx(114.12110830976698e9).epsilon(1e-10));
  CHECK(fj::post::poisson(b.hs_lower) == Approx(0.21182604228825597).epsilon(1e-10));
  CHECK(fj::post::youngs(b.hs_upper) == Approx(132.58533265115303e9).epsilon(1e-10));
  CHECK(fj::post::poisson(b.hs_upper) == Approx(0.21726382133930144).epsilon(1e-10));
  // Reuss <= HS- <= HS+ <= Voigt
  CHECK(b.reuss.K < b.hs_lower.K);
  CHECK(b.hs_upper.K < b.voigt.K);
  CHECK(b.reuss.G < b.hs_lower.G);
  CHECK(b.hs_upper.G < b.voigt.G);
}

TEST_CASE("bounds collapse on the pure phases and do not depend on the phase order", "[bounds]") {
  for (double f : {0.0, 1.0}) {
    const auto b = composite_bounds(glass, alumina, f);
    const Moduli& pure = f == 0 ? glass : alumina;
    for (const Moduli* m : {&b.hs_lower, &b.hs_upper, &b.voigt, &b.reuss}) {
      CHECK(m->K == Approx(pure.K).epsilon(1e-12));
      CHECK(m->G == Approx(pure.G).epsilon(1e-12));
    }
  }
  const auto a = composite_bounds(glass, alumina, 0.4), s = composite_bounds(alumina, glass, 0.6);
  CHECK(a.hs_lower.K == Approx(s.hs_lower.K).epsilon(1e-12));
  CHECK(a.hs_upper.G == Approx(s.hs_upper.G).epsilon(1e-12));
}

TEST_CASE("pores: HS upper bound in closed form, lower bound and Reuss zero", "[bounds]") {
  const double p = 0.2;
  const auto b = composite_bounds(glass, Moduli{0, 0}, p);
  // K+ = 4 K G (1 - p) / (3 p K + 4 G) for spherical pores (Hashin 1962)
  CHECK(b.hs_upper.K == Approx(4 * glass.K * glass.G * (1 - p) / (3 * p * glass.K + 4 * glass.G)).epsilon(1e-12));
  CHECK(b.hs_lower.K == 0);
  CHECK(b.hs_lower.G == 0);
  CHECK(b.reuss.K == 0);
  CHECK(fj::post::youngs(b.hs_lower) == 0);
  CHECK_THROWS(composite_bounds(glass, alumina, 1.5));
}
