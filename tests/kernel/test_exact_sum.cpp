// Order-independent force sums (src/kernel/exact_sum.h): the same contributions in any order
// give the same bits, close to the exact sum; values it cannot take are refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "exact_sum.h"

namespace {
struct Contribution {
  int atom;
  double f[3], t[3];
};

// contributions to 5 atoms spanning 14 decades around the references, both signs
std::vector<Contribution> random_contributions(unsigned seed, double fref, double tref) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1), decade(-12, 2);
  std::vector<Contribution> v(200);
  for (size_t k = 0; k < v.size(); ++k) {
    v[k].atom = static_cast<int>(k % 5);
    for (int c = 0; c < 3; ++c) {
      v[k].f[c] = u(gen) * fref * std::pow(10.0, decade(gen));
      v[k].t[c] = u(gen) * tref * std::pow(10.0, decade(gen));
    }
  }
  return v;
}

std::vector<double> summed(const std::vector<Contribution>& v, double fref, double tref) {
  fj::ExactSum s;
  s.set_scales(fref, tref);
  s.reserve(5);
  for (const Contribution& c : v) REQUIRE(s.add(c.atom, c.f, c.t));
  std::vector<double> out(30);
  for (int a = 0; a < 5; ++a) s.take(a, &out[6 * a], &out[6 * a + 3]);
  return out;
}
}  // namespace

TEST_CASE("exact sums: any order gives the same bits", "[exact_sum]") {
  const double fref = 78e9 * 1e-6, tref = fref * 1e-3;  // E* R^2 and E* R^3 for R = 1 mm
  std::vector<Contribution> v = random_contributions(7, fref, tref);
  const std::vector<double> first = summed(v, fref, tref);
  std::mt19937_64 gen(11);
  for (int k = 0; k < 50; ++k) {
    std::shuffle(v.begin(), v.end(), gen);
    const std::vector<double> again = summed(v, fref, tref);
    REQUIRE(std::memcmp(first.data(), again.data(), first.size() * sizeof(double)) == 0);
  }
}

TEST_CASE("exact sums: the exact sum to one rounding", "[exact_sum]") {
  const double fref = 2.5e3, tref = 1.7;
  const std::vector<Contribution> v = random_contributions(3, fref, tref);
  const std::vector<double> s = summed(v, fref, tref);
  for (int a = 0; a < 5; ++a)
    for (int c = 0; c < 6; ++c) {
      long double exact = 0, scale = 0;  // 64-bit mantissa: enough for 200 terms of 14 decades
      for (const Contribution& k : v)
        if (k.atom == a) {
          const double x = c < 3 ? k.f[c] : k.t[c - 3];
          exact += x;
          scale = std::max(scale, std::fabs(static_cast<long double>(x)));
        }
      CHECK(std::fabs(static_cast<long double>(s[6 * a + c]) - exact) <= 1e-15L * scale);
    }
}

TEST_CASE("exact sums: small contributions keep their bits", "[exact_sum]") {
  fj::ExactSum s;
  s.set_scales(1.0, 1.0);
  s.reserve(1);
  const double f[3] = {1e-8, -3.0e-7, 0.1234567890123456789}, t[3] = {1e-8, 2.0, -5.5};
  REQUIRE(s.add(0, f, t));
  double fo[3], to[3];
  s.take(0, fo, to);
  for (int c = 0; c < 3; ++c) {
    CHECK(fo[c] == f[c]);
    CHECK(to[c] == t[c]);
  }
}

TEST_CASE("exact sums: non-finite and out-of-range values are refused", "[exact_sum]") {
  fj::ExactSum s;
  s.set_scales(1.0, 1.0);
  s.reserve(1);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const double zero[3] = {0, 0, 0};
  const double bad[][3] = {{nan, 0, 0}, {0, inf, 0}, {0, 0, 1e10}};
  for (const auto& b : bad) {
    CHECK_FALSE(s.add(0, b, zero));
    CHECK_FALSE(s.add(0, zero, b));
  }
  double fo[3], to[3];
  s.take(0, fo, to);
  CHECK((fo[0] == 0 && fo[1] == 0 && fo[2] == 0 && to[0] == 0));
}

TEST_CASE("exact sums: a pair's opposite forces equal two separate adds, and take() starts again", "[exact_sum]") {
  fj::ExactSum a, b;
  a.set_scales(3.0, 0.01);
  b.set_scales(3.0, 0.01);
  a.reserve(2);
  b.reserve(2);
  const double f[3] = {1.2345678901234567, -2.5e-7, 3.3e-3}, ta[3] = {1e-4, -2e-5, 3e-9}, tb[3] = {-7e-5, 1e-6, 0};
  const double minus_f[3] = {-f[0], -f[1], -f[2]};
  for (int k = 0; k < 3; ++k) {
    REQUIRE(a.add_pair(0, 1, f, ta, tb));
    REQUIRE(b.add(0, f, ta));
    REQUIRE(b.add(1, minus_f, tb));
  }
  for (int atom = 0; atom < 2; ++atom) {
    double fa[3], tqa[3], fb[3], tqb[3];
    a.take(atom, fa, tqa);
    b.take(atom, fb, tqb);
    CHECK(std::memcmp(fa, fb, sizeof fa) == 0);
    CHECK(std::memcmp(tqa, tqb, sizeof tqa) == 0);
    a.take(atom, fa, tqa);  // taken: zero again
    CHECK((fa[0] == 0 && fa[1] == 0 && fa[2] == 0 && tqa[0] == 0 && tqa[1] == 0 && tqa[2] == 0));
  }
}

#include "fnv1a.h"

TEST_CASE("FNV-1a 64 gives the published values", "[fnv1a]") {
  CHECK(fj::fnv1a("", 0) == 0xcbf29ce484222325ull);  // the offset basis
  CHECK(fj::fnv1a("a", 1) == 0xaf63dc4c8601ec8cull);
  CHECK(fj::fnv1a("foobar", 6) == 0x85944171f73967e8ull);
}
