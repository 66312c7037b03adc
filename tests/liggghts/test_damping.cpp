// Cundall local damping (fix damping/local) on a bonded bar under a constant end force: it
// settles to the static closed-form elongation (n - 1) F / (k_n A), and the damping coefficient
// does not change that equilibrium.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "damping.h"
#include "sim.h"

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double R = 1e-3, kEmod = 78e9, kForce = 1.0;
constexpr int kN = 10;

double elongation(double alpha, int steps, double* ke = nullptr) {
  Sim s({"alpha index " + exact(alpha), "steps index " + std::to_string(steps)});
  s.deck("bar.in");
  if (ke) *ke = s.equal("c_ke");
  return s.x(kN, 0) - 0.002 * (kN - 1);
}
double static_elongation() {
  const double kn = kEmod / (2 * R), area = kPi * R * R;
  return (kN - 1) * kForce / (kn * area);  // n - 1 bonds in series, each carrying F
}
}  // namespace

TEST_CASE("Cundall damping of one component", "[damping]") {
  CHECK(fj::cundall_damped(10, 1, 0.7) == Approx(3));     // force along the motion: reduced
  CHECK(fj::cundall_damped(-10, 1, 0.7) == Approx(-17));  // against it: increased
  CHECK(fj::cundall_damped(10, -1, 0.7) == Approx(17));
  CHECK(fj::cundall_damped(10, 0, 0.7) == 10);            // no motion, no damping
  CHECK(*fj::check_damping(1.0) != '\0');
  CHECK(*fj::check_damping(0.7) == '\0');
}

TEST_CASE("a damped bonded bar settles to the static elongation", "[damping][deck]") {
  double ke = 0;
  const double u = elongation(0.7, 6000, &ke);
  INFO("elongation " << u << " m, static closed form " << static_elongation() << " m, KE " << ke);
  CHECK(u == Approx(static_elongation()).epsilon(1e-4));
  CHECK(ke < 1e-12 * kForce * static_elongation());
}

TEST_CASE("the damping coefficient does not change the equilibrium", "[damping][deck]") {
  const double strong = elongation(0.7, 6000), weak = elongation(0.3, 20000);
  INFO("alpha 0.7: " << strong << " m, alpha 0.3: " << weak << " m");
  CHECK(weak == Approx(strong).epsilon(1e-5));
  // without damping the bar still rings after the same time: damping is what settles it
  const double undamped = elongation(0.0, 6000);
  CHECK(std::fabs(undamped - static_elongation()) > 1e-3 * static_elongation());
}
