// Stiff and extreme cases on a bonded assembly (tests/decks/assembly.in, jittered FCC from
// tools/fj_lattice with an alumina-like inclusion): every run at 0.9 of the critical time
// step the add-on computes. Checked: energy conservation of the free elastic assembly
// (bounded energy, no NaN), and failures counted when loaded.
#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <string>
#include <vector>

#include "sim.h"

#ifndef FJ_TEST_DATA
#error "FJ_TEST_DATA must name the test data directory"
#endif

namespace {

// Deck variables: the case's own first (the first definition of an index variable wins).
std::vector<std::string> base(const std::vector<std::string>& extra) {
  std::vector<std::string> v = extra;
  for (const char* d : {"data index " FJ_TEST_DATA "/extreme.data", "emod2 index 340e9", "vpull index 0",
                        "gap index 6e-5",
                        "dtcrit index 1e-9"})  // run 0 at a safe step first, then 0.9 dt_crit
    v.push_back(d);
  return v;
}

// Loads the deck, measures the critical step with run 0 and sets dt = 0.9 of it.
void prepare(Sim& s) {
  s.deck("assembly.in");
  s.cmd("run 0");
  const double crit = s.equal("c_fjc[11]");
  REQUIRE(crit > 0);
  s.cmd("timestep " + exact(0.9 * crit));
}

double energy(Sim& s) { return s.equal("c_ke+c_rke+c_fjc[8]"); }

// Free elastic assembly released from random displacements: total energy must stay bounded.
// Velocity Verlet conserves a shadow energy: the measured one fluctuates by O((omega dt)^2),
// about 1 % near the limit, and must not grow. Returns the largest relative deviation.
double energy_drift(const std::vector<std::string>& vars, int steps) {
  Sim s(base(vars));
  prepare(s);
  s.cmd("displace_atoms inner random 2e-9 2e-9 2e-9 15485863 units box");  // all modes excited
  s.cmd("run 1");  // the bonds take up the displacement (shear included) in the first step
  const double e0 = energy(s);
  REQUIRE(e0 > 0);
  double first_half = 0, second_half = 0;
  for (int k = 0; k < 20; ++k) {
    s.cmd("run " + std::to_string(steps / 20));
    const double e = energy(s);
    REQUIRE(std::isfinite(e));
    double& worst = k < 10 ? first_half : second_half;
    worst = std::max(worst, std::fabs(e - e0) / e0);
  }
  UNSCOPED_INFO("energy deviation: first half " << first_half << ", second half " << second_half);
  CHECK(second_half < 2 * first_half + 1e-3);  // no growth
  CHECK(s.equal("c_fjc[6]+c_fjc[7]") == 0);    // stayed elastic
  return std::max(first_half, second_half);
}

}  // namespace

TEST_CASE("stiff inclusions (340 GPa in 78 GPa) at 0.9 dt_crit conserve energy", "[extreme]") {
  const double drift = energy_drift({"ten index 1e12", "coh index 1e12"}, 4000);
  INFO("relative energy drift " << drift);
  CHECK(drift < 0.05);
}

TEST_CASE("stiffness ratios K* = 0.5 and 20 at 0.9 dt_crit conserve energy", "[extreme]") {
  for (const char* k : {"0.5", "20"}) {
    const double drift = energy_drift({"ten index 1e12", "coh index 1e12", std::string("kratio index ") + k}, 4000);
    INFO("K* = " << k << ", relative energy drift " << drift);
    CHECK(drift < 0.05);
  }
}

TEST_CASE("zero and large installation gaps at 0.9 dt_crit conserve energy", "[extreme]") {
  for (const char* g : {"0", "3e-4"}) {  // 0 and 0.3 R0
    const double drift = energy_drift({"ten index 1e12", "coh index 1e12", std::string("gap index ") + g}, 4000);
    INFO("gap = " << g << ", relative energy drift " << drift);
    CHECK(drift < 0.05);
  }
}

TEST_CASE("a large gap bonds more neighbours than a zero gap", "[extreme]") {
  Sim zero(base({"gap index 0"})), large(base({"gap index 3e-4"}));
  zero.deck("assembly.in");
  large.deck("assembly.in");
  zero.cmd("run 0");
  large.cmd("run 0");
  const double nz = zero.equal("c_fjc[1]"), nl = large.equal("c_fjc[1]");
  INFO("bonds: gap 0 -> " << nz << ", gap 0.3 R0 -> " << nl);
  CHECK(nz > 0);
  CHECK(nl > 2 * nz);
}

// The ledger's failure counts equal the failed elements found in the bond states.
void check_failures_counted(Sim& s) {
  s.cmd("compute fjl_test all flatjoint/local");
  s.cmd("compute fjsum_test all reduce sum c_fjl_test[10] c_fjl_test[11]");
  s.cmd("thermo_style custom step c_fjc[6] c_fjc[7] c_fjsum_test[1] c_fjsum_test[2]");  // keep current
  s.cmd("run 0");
  CHECK(s.equal("c_fjsum_test[1]") == s.equal("c_fjc[6]"));
  CHECK(s.equal("c_fjsum_test[2]") == s.equal("c_fjc[7]"));
}

TEST_CASE("near-zero strengths: bonds fail everywhere, counted, the run stays finite", "[extreme]") {
  Sim s(base({"ten index 1", "coh index 1"}));
  prepare(s);
  s.cmd("displace_atoms inner random 2e-9 2e-9 2e-9 15485863 units box");  // every bond stressed
  const double bonds = s.equal("c_fjc[1]");
  s.cmd("run 2000");
  const double failed = s.equal("c_fjc[6]+c_fjc[7]");
  INFO("bonds " << bonds << ", element failures " << failed << ", intact bonds " << s.equal("c_fjc[3]"));
  CHECK(failed > 8 * bonds);                  // most of the 16 elements per bond
  CHECK(s.equal("c_fjc[3]") < 0.25 * bonds);  // intact: only bonds inside the unmoved grips (measured 17 %)
  CHECK(std::isfinite(s.equal("c_ke+c_rke+c_fjc[8]+c_fjc[9]+c_fjc[10]")));
  check_failures_counted(s);
}

TEST_CASE("stiff inclusions loaded in tension: failures counted, energies finite", "[extreme]") {
  Sim s(base({"vpull index 0.5", "gamma index 2e-3"}));
  prepare(s);
  s.cmd("run 3000");
  const double failed = s.equal("c_fjc[6]+c_fjc[7]");
  INFO("element failures " << failed);
  CHECK(failed > 0);
  CHECK(s.equal("c_fjc[4]+c_fjc[5]") > 0);  // damaged or broken bonds
  CHECK(std::isfinite(s.equal("c_ke+c_rke+c_fjc[8]+c_fjc[9]+c_fjc[10]")));
  CHECK(s.equal("c_fjc[9]") > 0);  // energy released by failures
  check_failures_counted(s);
}
