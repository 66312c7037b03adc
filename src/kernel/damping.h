// Local non-viscous damping (Cundall 1987, "Distinct element models of rock and soil
// structure"; PFC and ESyS-Particle use it for quasi-static loading): each force (or torque)
// component is reduced by alpha |F| in the direction of the current velocity component,
//   F_d = F - alpha |F| sign(v).
// It removes energy only while a body moves, and vanishes at static equilibrium (F = 0), so
// it does not change the equilibrium it leads to.
#pragma once

namespace fj {

inline double cundall_damped(double force, double velocity, double alpha) {
  if (velocity > 0) return force - alpha * (force < 0 ? -force : force);
  if (velocity < 0) return force + alpha * (force < 0 ? -force : force);
  return force;
}

// "" if alpha is valid, else the sentence naming the range.
inline const char* check_damping(double alpha) {
  return (alpha >= 0 && alpha < 1) ? "" : "alpha must be in [0, 1)";
}

}  // namespace fj
