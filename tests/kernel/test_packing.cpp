// Dense random packings: overlap-free at the target solid fraction, reproducible, coordination
// against a lattice of known neighbour count.
#include <catch2/catch.hpp>

#include <cmath>

#include "packing.h"

using fj::pack::Container;
using fj::pack::Faces;
using fj::pack::Packing;
using fj::pack::Spec;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Largest overlap by brute force over all pairs (minimum image on periodic axes).
double largest_overlap(const Packing& p) {
  double worst = 0;
  for (size_t i = 0; i < p.spheres.size(); ++i)
    for (size_t j = i + 1; j < p.spheres.size(); ++j) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        double d = p.spheres[j].x[k] - p.spheres[i].x[k];
        if (p.periodic[k]) d -= p.box[k] * std::nearbyint(d / p.box[k]);
        d2 += d * d;
      }
      worst = std::max(worst, p.spheres[i].r + p.spheres[j].r - std::sqrt(d2));
    }
  return worst;
}

Spec small(double phi) {
  Spec s;
  s.count = 800;
  s.rmin = 0.5e-3, s.rmax = 0.83e-3;
  s.phi = phi;
  s.periodic = {true, true, true};
  s.seed = 42;
  return s;
}
}  // namespace

TEST_CASE("periodic packing: target solid fraction, no overlap above the tolerance") {
  const Spec s = small(0.63);
  const Packing p = fj::pack::make_packing(s);
  REQUIRE(p.converged);
  REQUIRE(p.spheres.size() == 800u);
  double solid = 0;
  for (const auto& sp : p.spheres) {
    solid += 4.0 / 3.0 * kPi * sp.r * sp.r * sp.r;
    CHECK(sp.r >= s.rmin);
    CHECK(sp.r <= s.rmax);
    for (int k = 0; k < 3; ++k) CHECK((sp.x[k] >= 0 && sp.x[k] < p.box[k]));
  }
  CHECK(solid / (p.box[0] * p.box[1] * p.box[2]) == Approx(0.63).epsilon(1e-12));
  CHECK(largest_overlap(p) <= s.tolerance * 0.5 * (s.rmin + s.rmax) * (1 + 1e-9));
}

TEST_CASE("packing is reproducible for a seed and differs between seeds") {
  Spec s = small(0.6);
  const Packing a = fj::pack::make_packing(s), b = fj::pack::make_packing(s);
  s.seed = 43;
  const Packing c = fj::pack::make_packing(s);
  REQUIRE(a.spheres.size() == b.spheres.size());
  bool same = true, differs = false;
  for (size_t i = 0; i < a.spheres.size(); ++i)
    for (int k = 0; k < 3; ++k) same &= a.spheres[i].x[k] == b.spheres[i].x[k], differs |= a.spheres[i].x[k] != c.spheres[i].x[k];
  CHECK(same);
  CHECK(differs);
}

TEST_CASE("wall faces keep every sphere inside the box") {
  Spec s = small(0.58);
  s.periodic = {false, false, false};
  s.faces = Faces::wall;
  s.aspect = {1, 1, 2};
  const Packing p = fj::pack::make_packing(s);
  REQUIRE(p.converged);
  const double tol = s.tolerance * 0.5 * (s.rmin + s.rmax) * (1 + 1e-9);
  for (const auto& sp : p.spheres)
    for (int k = 0; k < 3; ++k) {
      CHECK(sp.x[k] - sp.r >= -tol);
      CHECK(sp.x[k] + sp.r <= p.box[k] + tol);
    }
  CHECK(p.box[2] == Approx(2 * p.box[0]).epsilon(1e-12));
  CHECK(largest_overlap(p) <= tol);
}

TEST_CASE("a cylinder cut from a periodic cell keeps centres inside and the solid fraction") {
  Spec s = small(0.63);
  s.count = 1500;
  s.periodic = {false, false, false};
  s.container = Container::cylinder;
  s.aspect = {1, 1, 1.5};
  const Packing p = fj::pack::make_packing(s);
  REQUIRE(p.converged);
  const double rc = 0.5 * p.box[0];
  for (const auto& sp : p.spheres) CHECK(std::hypot(sp.x[0] - rc, sp.x[1] - rc) < rc);
  CHECK(std::abs(static_cast<double>(p.spheres.size()) - 1500) < 0.05 * 1500);
  CHECK(p.phi == Approx(0.63).margin(0.02));  // centres-inside estimate of the solid fraction
  CHECK(p.box[2] == Approx(1.5 * p.box[0]).epsilon(1e-12));
}

TEST_CASE("coordination: simple-cubic lattice has 6 neighbours within a small gap, 18 within 0.5 R") {
  Packing p;
  const int n = 4;
  const double r = 1e-3, a = 2 * r;
  p.box = {n * a, n * a, n * a};
  p.periodic = {true, true, true};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) p.spheres.push_back({{(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a}, r});
  CHECK(fj::pack::coordination(p, 1e-6) == Approx(6));
  CHECK(fj::pack::coordination(p, 0.9 * r) == Approx(18));  // second shell at sqrt(2) a: gap 0.83 R
  CHECK(fj::pack::rattler_fraction(p, 1e-6, 7) == Approx(1));
  CHECK(fj::pack::rattler_fraction(p, 1e-6, 6) == Approx(0));
}

TEST_CASE("bad specs are refused with the field, value and range") {
  Spec s = small(0.63);
  s.phi = 0.7;
  CHECK_THAT(fj::pack::validate(s), Catch::Contains("phi 0.7: allowed (0, 0.66]"));
  s = small(0.63);
  s.rmax = 0.1e-3;
  CHECK_THAT(fj::pack::validate(s), Catch::Contains("rmax 0.0001: must be >= rmin 0.0005"));
  s = small(0.63);
  s.count = 20;
  CHECK_THAT(fj::pack::validate(s), Catch::Contains("--count 20: the x edge of the periodic cell"));
  s = small(0.63);
  s.container = Container::cylinder;
  s.periodic = {true, false, false};
  CHECK_THAT(fj::pack::validate(s), Catch::Contains("--container cylinder: only the axis z may be --periodic"));
  CHECK_THROWS_AS(fj::pack::make_packing(s), std::invalid_argument);
}
