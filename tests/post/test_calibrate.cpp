// Calibration searches (post/lib/calibrate.h) on a closed-form stand-in for the simulations:
// targets made by known parameters are recovered; out-of-range targets are reported with the
// range found; simulations run in batches (side by side) where the search allows.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "calibrate.h"

using namespace fj::post;

namespace {
// Monotonic laws with the shapes the decks show: nu rises with K* towards 0.3, E falls with K*
// and is proportional to E*, the strength nearly proportional to sigma0, E_s / E_ap falls with 1/m.
Measured model(const Job& j) {
  const LocalParams& p = j.p;
  Measured m;
  m.ok = true;
  const double inv_m = std::isinf(p.m) ? 0 : 1 / p.m;
  m.nu = 0.3 * (p.K - 1) / (p.K + 2);
  m.E = 0.8 * p.E / (1 + 0.15 * (p.K - 1)) * (1 - 0.3 * inv_m) * (1 + 0.2 * (p.gap / 1e-4 - 1));
  if (j.test == Test::compression) m.E *= 1 + 0.05 * std::exp(-p.gap / 5e-5);
  m.strength = 1.08 * std::pow(p.sigma0, 0.97) * std::pow(6e6, 0.03) * (1 - 0.5 * inv_m);
  m.es_ratio = 1 - 0.9 * inv_m / (1 + inv_m);
  // softening elements raise the apparent strength (measured: x1.9 at G_I = 20 J/m^2 on the
  // 5,000-sphere bar) and the WST's G_f is about 3 G_I plus what the strength adds
  m.strength *= 1 + 0.9 * p.gI / (p.gI + 5);
  if (j.test == Test::wst) m.gf = 2.9 * p.gI * std::pow(p.sigma0 / 6e6, 0.15) + 0.5, m.sigma_nt = 0.7 * m.strength;
  m.seconds = 1;
  return m;
}

struct Counting {
  int calls = 0, jobs = 0, largest_batch = 0;
  Evaluator evaluator() {
    return [this](const std::vector<Job>& js) {
      ++calls, jobs += static_cast<int>(js.size());
      largest_batch = std::max(largest_batch, static_cast<int>(js.size()));
      std::vector<Measured> r;
      for (const auto& j : js) r.push_back(model(j));
      return r;
    };
  }
};

Target rel(double v, double tol) { return {true, v, tol, true}; }
Target abs_(double v, double tol) { return {true, v, tol, false}; }
}  // namespace

TEST_CASE("round trip: E and nu of known E*, K* are recovered", "[calibrate]") {
  LocalParams truth;
  truth.E = 123e9, truth.K = 5.5;
  const Measured m = model({Test::probe, truth});
  Targets t;
  t.E = rel(m.E, 0.01), t.nu = abs_(m.nu, 0.005);
  Counting c;
  const Calibration cal = calibrate(t, LocalParams{}, c.evaluator());
  REQUIRE(cal.all_reached);
  CHECK(std::abs(cal.elastic.nu - m.nu) <= 0.005);
  CHECK(std::abs(cal.elastic.E / m.E - 1) <= 0.01);
  CHECK(cal.params.K == Approx(truth.K).epsilon(0.1));
  CHECK(cal.params.E == Approx(truth.E).epsilon(0.05));
  CHECK(c.largest_batch == 2);  // the first two K* points side by side
  CHECK(c.jobs < 14);           // secant steps, not a grid
}

TEST_CASE("round trip: uniform strength, then Weibull m and sigma0 for E_s / E_ap and strength", "[calibrate]") {
  LocalParams truth;
  truth.sigma0 = 9e6;
  Targets t;
  t.elastic = Test::tension;
  t.strength = rel(model({Test::tension, truth}).strength, 0.02);
  Counting c;
  Calibration cal = calibrate(t, LocalParams{}, c.evaluator());
  REQUIRE(cal.all_reached);
  CHECK(cal.params.sigma0 == Approx(9e6).epsilon(0.03));
  CHECK(c.jobs <= 5);

  truth.m = 4, truth.E = 30e9, truth.sigma0 = 4e6;
  const Measured w = model({Test::tension, truth});
  Targets q;
  q.elastic = Test::tension;
  q.E = rel(w.E, 0.01), q.es_ratio = abs_(w.es_ratio, 0.02), q.strength = rel(w.strength, 0.02);
  cal = calibrate(q, LocalParams{}, c.evaluator());
  REQUIRE(cal.all_reached);
  CHECK(std::abs(cal.tension.es_ratio - w.es_ratio) <= 0.02);
  CHECK(std::abs(cal.tension.strength / w.strength - 1) <= 0.02);
  CHECK(std::abs(cal.tension.E / w.E - 1) <= 0.01);
  CHECK(cal.params.m == Approx(4).epsilon(0.3));
}

TEST_CASE("the gap grows until compression and tension stiffness match", "[calibrate]") {
  Targets t;
  t.match_gap = true, t.gap_tol = 0.01;
  LocalParams start;
  start.gap = 2e-5;
  Counting c;
  const Calibration cal = calibrate(t, start, c.evaluator());
  REQUIRE(cal.stages.size() == 1);
  CHECK(cal.stages[0].reached);
  CHECK(0.05 * std::exp(-cal.params.gap / 5e-5) <= 0.01);
  CHECK(0.05 * std::exp(-cal.params.gap / 1.5 / 5e-5) > 0.01);  // the smallest gap of the 1.5x ladder
}

TEST_CASE("an unreachable Poisson's ratio is reported with the range found", "[calibrate]") {
  Targets t;
  t.nu = abs_(0.4, 0.005);
  Counting c;
  const Calibration cal = calibrate(t, LocalParams{}, c.evaluator());
  REQUIRE(!cal.stages.empty());
  const Stage& s = cal.stages[0];
  CHECK_FALSE(s.reachable);
  CHECK_FALSE(cal.all_reached);
  CHECK(s.range_hi == Approx(0.3 * 99.0 / 102.0).epsilon(1e-9));  // nu at the K* bound 100
  CHECK(s.note.find("unreachable") == 0);
  CHECK(c.jobs < 12);  // stops at the bound instead of looping
}

TEST_CASE("simulation log lines round-trip exactly, nan included, torn lines are refused", "[calibrate]") {
  Measured m;
  m.E = 1.0 / 3.0 * 1e11, m.strength = 6.123456789012345e6, m.es_ratio = 0.6240000000000001, m.seconds = 12.5;
  const std::string line = log_line("tension gap 0.0001 E 7.8e+10 K 2 sigma0 6e+06 m inf", m);
  std::string key;
  Measured back;
  REQUIRE(parse_log_line(line, key, back));
  CHECK(key == "tension gap 0.0001 E 7.8e+10 K 2 sigma0 6e+06 m inf");
  CHECK(back.E == m.E);  // bit for bit: a replay takes the same secant steps
  CHECK(std::isnan(back.nu));
  CHECK(back.strength == m.strength);
  CHECK(back.es_ratio == m.es_ratio);
  CHECK(back.seconds == 12.5);
  CHECK(back.ok);
  CHECK_FALSE(parse_log_line(line.substr(0, line.size() - 6), key, back));  // killed while writing
  CHECK_FALSE(parse_log_line("no separator", key, back));
}

TEST_CASE("a Weibull search that starts at the m bound moves towards larger m", "[calibrate]") {
  LocalParams truth, start;
  truth.m = 3, start.m = 1;  // start at --m-min: the partner point equals the start
  Targets t;
  t.elastic = Test::tension;
  t.es_ratio = abs_(model({Test::tension, truth}).es_ratio, 0.02);
  Counting c;
  const Calibration cal = calibrate(t, start, c.evaluator());
  CHECK(cal.stages[0].reachable);
  CHECK(cal.all_reached);
  CHECK(cal.params.m > 1.5);
}

TEST_CASE("an unmatched gap stage is not reported as reached", "[calibrate]") {
  Targets t;
  t.match_gap = true, t.gap_tol = 1e-9;  // the stand-in never matches this closely
  Counting c;
  const Calibration cal = calibrate(t, LocalParams{}, c.evaluator());
  REQUIRE(cal.stages.size() == 1);
  CHECK_FALSE(cal.stages[0].reached);
  CHECK_FALSE(cal.all_reached);
  CHECK(cal.params.gap == Approx(1e-4 * 1.5 * 1.5 * 1.5 * 1.5 * 1.5).epsilon(1e-9));  // the best (largest) gap tried
}

TEST_CASE("a log line joined to a torn one is refused", "[calibrate]") {
  Measured m;
  m.E = 1e10, m.seconds = 1;
  const std::string a = log_line("probe gap 0.0001 E 7.8e+10 K 2", m), b = log_line("probe gap 0.0001 E 7.8e+10 K 4", m);
  std::string key;
  Measured back;
  CHECK_FALSE(parse_log_line(a.substr(0, a.find(" nu ") + 7) + b, key, back));
  CHECK_FALSE(parse_log_line(a + " extra", key, back));
}

TEST_CASE("round trip: strength and G_f of softening elements, coupled, reached in rounds", "[calibrate]") {
  LocalParams truth;
  truth.sigma0 = 5e6, truth.gI = 25;
  Targets t;
  t.elastic = Test::tension;
  t.strength = rel(model({Test::tension, truth}).strength, 0.02);
  t.gf = rel(model({Test::wst, truth}).gf, 0.05);
  LocalParams start;
  start.gI = 10;
  Counting c;
  const Calibration cal = calibrate(t, start, c.evaluator());
  REQUIRE(cal.all_reached);
  CHECK(std::abs(cal.tension.strength / t.strength.value - 1) <= 0.02);
  CHECK(std::abs(cal.wst.gf / t.gf.value - 1) <= 0.05);
  CHECK(cal.params.gI == Approx(25).epsilon(0.1));
  CHECK(cal.params.sigma0 == Approx(5e6).epsilon(0.05));
  bool g_stage = false;
  for (const Stage& s : cal.stages) g_stage = g_stage || (s.name == "G_I" && s.quantity == "G_f");
  CHECK(g_stage);
  CHECK(c.jobs <= 12);
}

TEST_CASE("a G_f target on several packings is met by their mean, each evaluation one batch of them", "[calibrate]") {
  // the packings' G_f scatter by -15 %, 0 and +24 % about the model (one packing alone would
  // calibrate G_I to its own, 15 % off the mean)
  const double scatter[3] = {0.85, 1.0, 1.24};
  std::vector<size_t> batches;
  int wst_jobs = 0;
  const Evaluator run = [&](const std::vector<Job>& js) {
    batches.push_back(js.size());
    std::vector<Measured> r;
    for (const Job& j : js) {
      r.push_back(model(j));
      if (j.test != Test::wst) {
        REQUIRE(j.packing == 0);
        continue;
      }
      REQUIRE(j.packing == wst_jobs++ % 3);
      r.back().gf *= scatter[j.packing];
    }
    return r;
  };
  LocalParams truth;
  truth.gI = 25;
  Targets t;
  t.gf = rel(model({Test::wst, truth}).gf * (0.85 + 1.0 + 1.24) / 3, 0.02);
  t.wst_packings = 3;
  LocalParams start;
  start.gI = 10;
  const Calibration cal = calibrate(t, start, run);
  REQUIRE(cal.all_reached);
  CHECK(cal.wst.packings == 3);
  CHECK(std::abs(cal.wst.gf / t.gf.value - 1) <= 0.02);
  CHECK(cal.params.gI == Approx(25).epsilon(0.03));
  const double g = model({Test::wst, cal.params}).gf;  // the spread of the three
  const double mean = g * (0.85 + 1.0 + 1.24) / 3;
  const double sd = g * std::sqrt((std::pow(0.85 - 1.03, 2) + std::pow(1.0 - 1.03, 2) + std::pow(1.24 - 1.03, 2)) / 2);
  CHECK(cal.wst.gf == Approx(mean).epsilon(1e-12));
  CHECK(cal.wst.gf_sd == Approx(sd).epsilon(1e-12));
  CHECK(wst_jobs % 3 == 0);
  for (size_t b : batches) CHECK(b % 3 == 0);  // each evaluation's packings side by side
  CHECK(cal.simulations == wst_jobs);
  int staged = 0;
  for (const Stage& s : cal.stages) staged += s.simulations;
  CHECK(staged <= cal.simulations);  // the final check of the targets is not a stage's
  CHECK(staged % 3 == 0);
  t.wst_packings = 0;
  CHECK_THROWS_WITH(calibrate(t, start, run), Catch::Contains("WST packings 0: allowed >= 1"));
}

TEST_CASE("a G_f target without softening elements is refused before any simulation", "[calibrate]") {
  Targets t;
  t.gf = rel(60, 0.05);
  Counting c;
  CHECK_THROWS_WITH(calibrate(t, LocalParams{}, c.evaluator()), Catch::Contains("start G_I > 0"));
  CHECK(c.jobs == 0);
}

TEST_CASE("a WST's log line carries G_f and sigma_NT, a brittle one is as before", "[calibrate]") {
  Measured m;
  m.gf = 61.23456789012345, m.sigma_nt = 4.2e6 / 3, m.seconds = 100;
  const std::string key = "wst gap 0.0001 E 7.8e+10 K 2 sigma0 6000000 m inf gI 20";
  const std::string line = log_line(key, m);
  std::string k;
  Measured back;
  REQUIRE(parse_log_line(line, k, back));
  CHECK(k == key);
  CHECK(back.gf == m.gf);
  CHECK(back.sigma_nt == m.sigma_nt);
  CHECK(std::isnan(back.E));
  Measured b;
  b.E = 5e10, b.seconds = 1;
  CHECK(log_line("probe gap 0.0001 E 7.8e+10 K 2", b).find("gf") == std::string::npos);
  CHECK_FALSE(parse_log_line(line.substr(0, line.find(" sigma_nt ")) + " end", k, back));  // gf without sigma_nt
  Measured bad;
  bad.seconds = 1;
  bad.gf = kNaN;
  CHECK_FALSE(parse_log_line(log_line(key, bad), k, back));  // neither E nor gf: a failed run
}
