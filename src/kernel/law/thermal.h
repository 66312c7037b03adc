// Sub-model of the flat-joint law: thermal expansion of a bond's rest length.
//
// Each sphere expands by its thermal strain e = alpha (T - T_ref) (per atom type), and so does
// the half of the bond it contributes: the rest length is h1 (1 + e1) + h2 (1 + e2), with h1, h2
// the two halves at the reference temperature, h1 - h2 = r1_ref - r2_ref (the interface sits
// where the spheres' surfaces meet) and r_ref = r / (1 + e). With d0 = h1 + h2 stored at
// installation, a single-phase bond heated uniformly has rest length d0 (1 + e): it expands by
// exactly alpha dT with no force (docs/cohesion_flatjoint.md, "Thermal expansion").
#pragma once

#include "../pair.h"

namespace fj::law {

inline bool thermal(const Pair& p) { return p.e1 != 0 || p.e2 != 0; }

// r1_ref - r2_ref: the halves' difference at the reference temperature.
inline double reference_radius_difference(const Pair& p) { return p.r1 / (1 + p.e1) - p.r2 / (1 + p.e2); }

// Rest length now of a bond whose reference rest length is d0.
inline double rest_length(double d0, const Pair& p) {
  if (!thermal(p)) return d0;
  return d0 * (1 + 0.5 * (p.e1 + p.e2)) + 0.5 * reference_radius_difference(p) * (p.e1 - p.e2);
}

// The reference rest length of a bond installed stress-free at centre distance d now.
inline double reference_rest_length(double d, const Pair& p) {
  if (!thermal(p)) return d;
  return (d - 0.5 * reference_radius_difference(p) * (p.e1 - p.e2)) / (1 + 0.5 * (p.e1 + p.e2));
}

}  // namespace fj::law
