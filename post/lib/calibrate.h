// Calibration of local flat-joint parameters to apparent targets (seed section 2.2, Fig. 4, and
// section 4.2.3), in the seed's order: installation gap (tension and compression stiffness
// match), K* for Poisson's ratio, E* for Young's modulus, the local tensile strength for the
// apparent strength; for quasi-brittle targets the Weibull modulus m for E_s / E_ap and the
// scale sigma_0 for the strength; last, for a fracture-energy target, the softening elements'
// mode I fracture energy G_I for the G_f of a wedge splitting test (docs/fjcalibrate.md). No LIGGGHTS types: simulations are behind `Evaluator`, so the
// searches are unit-tested on closed-form models.
//
// Searches use what is known of the relations: E_ap is proportional to E* (one proportional
// step, then secant), the apparent strength nearly proportional to the local strength; nu rises
// with K* and E_s / E_ap falls with 1 / m (bracketing, then secant steps on a monotonic
// function, with the first two points run side by side). A target outside the range the bounds
// of a parameter give is reported unreachable with the range found.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace fj::post {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct LocalParams {
  double gap = 1e-4;      // installation gap [m]
  double E = 78e9;        // flat-joint E* [Pa]
  double K = 2;           // stiffness ratio K* = k_n / k_s
  double sigma0 = 6e6;    // local tensile strength (m = inf) or Weibull scale [Pa]
  double m = kInf;        // Weibull modulus (inf: uniform)
  double gI = 0;          // softening elements' mode I fracture energy [J/m^2] (0: brittle elements)
};

// Which simulation gives a measurement.
enum class Test {
  probe,        // periodic cell, elastic probes: E, nu
  compression,  // the same probes with the opposite strain sign: E in compression
  tension,      // uniaxial tension to failure: E_ap, strength, E_s / E_ap
  wst,          // wedge splitting test to the G_f cut-off: G_f, sigma_NT
};

struct Measured {
  double E = kNaN, nu = kNaN, strength = kNaN, es_ratio = kNaN;
  double gf = kNaN, sigma_nt = kNaN;  // wedge splitting test: G_f [J/m^2], sigma_NT [Pa]
  // a WST over several packings: gf and sigma_nt are their means, these the sample standard
  // deviations and the count (one packing: sd NaN, count 1)
  double gf_sd = kNaN, sigma_nt_sd = kNaN;
  int packings = 1;
  double seconds = 0;  // run time of the simulation
  bool ok = false;
  std::string error;   // why a simulation failed
};

struct Job {
  Test test;
  LocalParams p;
  int packing = 0;  // a WST's prism: index into the WST specimens (the searches ask for 0; calibrate expands)
};

// Runs a batch of independent simulations (side by side where it can) and returns one result each.
using Evaluator = std::function<std::vector<Measured>(const std::vector<Job>&)>;

struct Target {
  bool set = false;
  double value = kNaN;
  double tol = kNaN;     // accepted error (relative for E and strength, absolute for nu and E_s / E_ap)
  bool relative = true;
};

struct Targets {
  Target E, nu, strength, es_ratio, gf;  // gf: the WST's G_f (relative tolerance)
  int wst_packings = 1;          // G_f (and sigma_NT) is the mean of the WSTs on this many prisms, run side by side
  bool match_gap = false;        // run the gap stage
  double gap_tol = 0.01;         // |E_compression / E_tension - 1| accepted
  Test elastic = Test::probe;    // where E (and nu) are measured: probe (periodic cell) or tension
};

struct Limits {
  double K_lo = 1, K_hi = 100;       // stiffness ratio range searched for nu
  double m_lo = 1;                   // lowest Weibull modulus searched for E_s / E_ap
  double gap_hi_factor = 8;          // the gap may grow to this factor of the start
  int max_steps = 8;                 // secant steps per stage
  int max_rounds = 3;                // passes over the stages when later stages disturb earlier ones
};

struct Stage {
  std::string name;        // "gap", "K*", "E*", "t", "m", "sigma0"
  std::string quantity;    // "E_c/E_t", "nu", "E", "strength", "E_s/E_ap"
  double target = kNaN, achieved = kNaN, error = kNaN, value = kNaN;  // value: the parameter found
  int simulations = 0;
  bool reached = false, reachable = true;
  double range_lo = kNaN, range_hi = kNaN;  // reachable range found (unreachable targets)
  std::string note;
};

struct Calibration {
  LocalParams params;
  std::vector<Stage> stages;
  Measured elastic, tension, wst;  // last measurements at the final parameters
  int simulations = 0;        // simulations asked for (cached ones included)
  bool all_reached = false;
};

// Runs the stages the targets call for, starting from `start`.
Calibration calibrate(const Targets& targets, const LocalParams& start, const Evaluator& run, const Limits& limits = {});

// The simulation log's line: "<key> | E .. nu .. strength .. es_ratio .. seconds .. end" with the
// results in all 17 digits (a replay recomputes the same next parameters bit for bit); a WST's
// line adds "gf .. sigma_nt .." before "end".
std::string log_line(const std::string& key, const Measured& m);
// Parses a log line; false, with the reason in *why, for a line that is not whole: without the
// closing "end" (a run killed while writing), without one of the five values, with a value that
// is not a number, or with neither a finite E nor a finite gf (a failed simulation). Such a
// simulation runs again.
bool parse_log_line(const std::string& line, std::string& key, Measured& m, std::string* why = nullptr);

// Error of `achieved` against a target (relative or absolute as the target says).
double target_error(const Target& t, double achieved);

}  // namespace fj::post
