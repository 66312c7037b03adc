// Softening elements in a deck (tests/decks/two_spheres.in with flatjointFractureEnergy): two
// spheres pulled apart by fix move, the force on the held sphere against the law of
// docs/cohesion_flatjoint.md ("Softening") at every checkpoint, the ledger of compute flatjoint
// against G_I A_b, the counts of softening and separated elements; the swapped atom order.
#include <catch2/catch.hpp>

#include <cmath>

#include "law/softening.h"
#include "sim.h"

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double R = 1e-3, kEmod = 78e9, kDt = 1e-8, kV = 0.5, kT = 6e6, kG = 20;
const double kn = kEmod / (2 * R), A = kPi * R * R;

// the law in pure tension, written out: onset u0 = t / k_n, linear end w_c = 2 G / t, exponential
// decay length delta_s = (G - t u0 / 2) / (t (1 - rho)), cut at rho of the peak
double damage(int shape, double u) {
  const double u0 = kT / kn;
  if (u <= u0) return 0;
  if (shape == 1) {
    const double wc = 2 * kG / kT;
    return u >= wc ? 1 : wc * (u - u0) / (u * (wc - u0));
  }
  const double rho = fj::law::kExponentialResidual, ds = (kG - 0.5 * kT * u0) / (kT * (1 - rho));
  return u >= u0 + std::log(1 / rho) * ds ? 1 : 1 - u0 * std::exp(-(u - u0) / ds) / u;
}
}  // namespace

TEST_CASE("two spheres with softening: the force follows the law, the ledger dissipates G_I A_b", "[deck][softening]") {
  for (int shape : {1, 2}) {
    for (int first : {1, 2}) {  // the held sphere has tag 1, then tag 2 (i/j swap)
      INFO("shape " << shape << ", held sphere's tag " << first);
      Sim s({"motion index 1", "vx index " + exact(kV), "steps index 0", "gI index " + exact(kG), "gII index 100",
             "ten index " + exact(kT), "coh index 12e6", "shape index " + std::to_string(shape),
             "first index " + std::to_string(first)});
      s.deck("two_spheres.in");
      const int held = first == 1 ? 1 : 2;
      double worst = 0;
      int softening_seen = 0;
      const int chunk = 40, chunks = shape == 1 ? 450 : 1200;  // past the separation (w_c = 6.7e-6 m)
      for (int k = 1; k <= chunks; ++k) {
        s.cmd("run " + std::to_string(chunk));
        const double u = kV * kDt * chunk * k;
        const double expected = (1 - damage(shape, u)) * kn * A * u;
        worst = std::max(worst, std::fabs(s.f(held, 0) - expected) / (kT * A));
        if (s.equal("c_fjc[14]") == 16) ++softening_seen;
      }
      CHECK(worst < 1e-9);             // the force on the held sphere is the law
      CHECK(softening_seen > 10);      // all 16 elements softened together for a while
      CHECK(s.equal("c_fjc[15]") == 16);  // 16 elements started to soften
      CHECK(s.equal("c_fjc[6]") == 16);   // and separated in tension
      CHECK(s.equal("c_fjc[9]") == Approx(kG * A).epsilon(1e-10));   // the ledger: G_I A_b
      CHECK(s.equal("c_fjc[12]") == Approx(kG * A).epsilon(1e-10));  // all of it in mode I
      CHECK(s.equal("c_fjc[13]") == Approx(0).margin(1e-12 * kG * A));
    }
  }
}

TEST_CASE("two spheres with softening: the critical time step is that of the intact bond", "[deck][softening]") {
  // softening only lowers stiffnesses (the closed faces keep k_n): the set-up's critical step is the
  // brittle deck's, to the last digit printed
  auto dt_crit = [](bool softening) {
    Sim s({"motion index 1", "vx index 0", "steps index 0", "gI index " + std::string(softening ? "20" : "0"),
           "gII index 100", "ten index 6e6", "coh index 12e6"});
    s.deck("two_spheres.in");
    return s.equal("c_fjc[11]");
  };
  const double brittle = dt_crit(false), softening = dt_crit(true);
  CHECK(brittle > 0);
  CHECK(softening == brittle);
}
