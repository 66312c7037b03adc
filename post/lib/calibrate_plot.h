// fjcalibrate's achieved-vs-target curve: per target (E, nu, strength, E_s / E_ap) the value each
// simulation achieved over the target, against the simulation's number, with the tolerance band
// (WORK/calibration.png; docs/fjcalibrate.md). The traces are plain data (unit-tested); the PNG
// goes through post/lib/plot.h (whole or absent).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "calibrate.h"

namespace fj::post {

struct TargetTrace {
  std::string quantity;            // "E", "nu", "strength", "E_s/E_ap"
  double target = 0, tol = 0;
  bool relative = true;            // tol relative (E, strength) or absolute (nu, E_s / E_ap)
  std::vector<double> simulation;  // 1-based number of the simulation in the order asked
  std::vector<double> achieved;    // what it measured [Pa for E and strength]
  // the band of achieved / target that is accepted: 1 -+ tol (relative) or 1 -+ tol / target
  double band() const { return relative ? tol : tol / target; }
};

using History = std::vector<std::pair<Job, Measured>>;

// The traces of the targets set, from the simulations in the order they were asked (failed ones
// skipped): E from the probes (or the tension test with elastic = tension), nu from the probes,
// strength and E_s / E_ap from the tension tests.
std::vector<TargetTrace> target_traces(const Targets& targets, const History& history);

// achieved / target against the simulation number, one curve with markers per target, the band
// dashed; throws when there is nothing to draw.
void calibration_png(const std::string& out, const std::vector<TargetTrace>& traces);

}  // namespace fj::post
