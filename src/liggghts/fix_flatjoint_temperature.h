// fix ID group flatjoint/temperature ramp Ta Tb rate R
// fix ID group flatjoint/temperature field v_name
// Prescribes the temperature of the group's atoms in the per-atom property Temp (the one fix
// heat/gran uses, created here if the deck has none): a uniform ramp from Ta to Tb at R K/s of
// simulated time from the fix's first run on, then held at Tb; or an atom-style variable [K]
// evaluated before every force computation. The elapsed time of the ramp is written to restart
// files, so a restart continues the ramp. compute_scalar: the ramp's temperature now (field: the
// group's mean). docs/fix_flatjoint_temperature.md.
#pragma once

#include <string>
#include <vector>

#include "fix.h"

namespace fjl {

class FixFlatJointTemperature : public LAMMPS_NS::Fix {
public:
  FixFlatJointTemperature(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void post_create() override;
  void init() override;  // before the run's set-up: the temperatures of its first force computation
  void post_integrate() override;
  double compute_scalar() override;
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

  // the ramp's temperature after `elapsed` seconds [K]
  double ramp_temperature(double elapsed) const;

private:
  void apply();
  double* temperatures() const;
  void create_temperature_property();

  bool ramp_ = true;
  double ta_ = 0, tb_ = 0, rate_ = 0;
  std::string variable_;
  double elapsed_ = 0;  // simulated time since the ramp started [s]
  double field_mean_ = 0;
  std::vector<double> values_;  // field: the variable's values, per owned atom
};

}  // namespace fjl
