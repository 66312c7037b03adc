// The quantities the flat-joint law works on: a bond's parameters, the pair's kinematic state
// in canonical order (body 1 = lower atom tag) and the result of one evaluation.
#pragma once

#include "layout.h"

namespace fj {

struct Material;

struct BondParams {
  double kn;       // normal stiffness per area k_n = E*/(R1+R2) [Pa/m]  (Potyondy 2012 "emod" method)
  double ks;       // shear stiffness per area k_s = k_n / K* [Pa/m]
  double rb;       // interface radius R_b = lambda min(R1,R2) [m]
  double tan_phi;  // tan(phi)
  double mu;       // residual friction coefficient
  const Material* soft = nullptr;  // the type pair's softening law (fracture energies), nullptr: brittle elements
};

// Relative translation is taken from the positions (x2 - x1 now and at the last update), so it
// holds for integrated spheres (half-step velocities) and prescribed ones (fix move) alike;
// rotation from the spins w, as LIGGGHTS keeps no orientation.
// Thermal strains e = alpha (T - T_ref) of the two spheres (0 without thermal expansion) scale
// each sphere's contribution to the bond's rest length (law/thermal.h); r1, r2 are the radii
// now, already expanded.
struct Pair {
  Vec3 x1, x2, w1, w2;
  double r1, r2;
  double e1 = 0, e2 = 0;
};

struct Result {
  Vec3 force1 = Vec3::Zero(), torque1 = Vec3::Zero();  // on body 1 (torque about its centre)
  Vec3 force2 = Vec3::Zero(), torque2 = Vec3::Zero();  // on body 2
  Vec3 moment2 = Vec3::Zero();  // moment on body 2 about the interface centre
  double normal_force = 0;      // sum of element normal forces, tension positive [N]
  double gap = 0;               // surface gap of the pair, |x2 - x1| - R1 - R2 [m]
  int new_tension = 0;          // elements that failed (separated) in tension in this update
  int new_shear = 0;            // elements that failed (separated) in shear in this update
  int new_softening = 0;        // elements that started to soften in this update
  int snap_back = 0;            // elements whose softening law would snap back (the set-up refuses such decks)
  double released = 0;          // energy dissipated by fracture in this update [J]: the strain energy brittle
                                // failures released and what softening elements dissipated, = fracture_I + fracture_II
  double fracture_I = 0;        // ... of it in mode I (tensile failures; the opening share of softening) [J]
  double fracture_II = 0;       // ... in mode II (shear failures; the sliding share of softening) [J]
  double friction = 0;          // energy dissipated by friction in this update [J]
  double stored = 0;            // strain energy in the bond after the update [J] (when asked)
  double motion = 0;            // relative motion over the step at the interface: centre
                                // displacement + R_b x rotation [m] (0 when not advanced)
};

}  // namespace fj
