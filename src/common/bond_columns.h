// Columns of `compute flatjoint/local` (one row per bond), shared by the compute and the post
// tools: dump local writes them as c_<ID>[k] with k = index + 1 (docs/compute_flatjoint.md).
// Plain C++: no LIGGGHTS types, so post/ can include it.
#pragma once

#include <string>

namespace fj::columns {

enum : int {
  kTag1 = 0,          // lower atom tag of the pair
  kTag2,              // higher atom tag
  kCentreX,           // interface centre [m] (3 columns)
  kCentreY,
  kCentreZ,
  kNormalX,           // unit normal from the lower to the higher tag (3 columns)
  kNormalY,
  kNormalZ,
  kIntact,            // elements still bonded, undamaged
  kFailedTension,     // elements failed in tension
  kFailedShear,       // elements failed in shear
  kState,             // 0 intact, 1 partly damaged (softening or separated elements), 2 broken
  kStepFirst,         // step of the first element failure (-1 none)
  kStepLast,          // step of the last element failure (-1 none)
  kTensileStrength,   // local tensile strength t of the bond [Pa]
  kCohesion,          // local cohesion c of the bond [Pa]
  kRadius,            // interface radius R_b [m]
  kNormalForce,       // sum of element normal forces, tension positive [N]
  kShearForce,        // magnitude of the shear force [N]
  kType1,             // atom type of the lower tag (phase pairs: matrix, interface, inclusion)
  kType2,             // atom type of the higher tag
  kSoftening,         // elements softening (0 < D < 1; flatjointFractureEnergy)
  kDamage,            // the elements' damage, area-weighted (softening: D, separated: 1)
  kCount
};

// Short names (documentation, JSON keys, .vtp array names), in column order.
inline constexpr const char* kNames[kCount] = {
    "tag1",   "tag2",           "centre_x",       "centre_y",       "centre_z",
    "normal_x", "normal_y",     "normal_z",       "intact",         "failed_tension",
    "failed_shear", "state",    "step_first",     "step_last",      "tensile_strength",
    "cohesion", "radius",       "normal_force",   "shear_force", "type1", "type2", "softening", "damage"};

// The dump-local column header of column c for compute ID `id`: "c_fjl[3]" for kCentreX.
inline std::string dump_name(const std::string& id, int c) {
  return "c_" + id + "[" + std::to_string(c + 1) + "]";
}

}  // namespace fj::columns
