// Sub-model 1 of the flat-joint law: kinematics of a bonded pair over one step, for one bond. The
// formulas are law/kinematics.inl, templates on the number type that the batched kernel runs on
// four bonds at once (flatjoint_batch.cpp); this header gives them a bond's stored state.
// Inline: it runs for every bond every step.
#pragma once

#include "../bond_state.h"
#include "../pair.h"
#include "number.h"
#include "thermal.h"

namespace fj::law {
#include "kinematics.inl"

using Frame = FrameOf<double>;
using Kinematics = KinematicsOf<double>;

// The frame of a first axis guess and a unit normal n (at installation).
inline Frame orthonormal(const Vec3& t1_guess, const Vec3& n) {
  Frame f;
  f.n = n;
  f.t1 = (t1_guess - t1_guess.dot(n) * n).normalized();
  f.t2 = n.cross(f.t1);
  return f;
}

inline StepInputs<double> step_inputs(ConstBondView b, const Pair& p) {
  return {p.x1, p.x2, p.w1, p.w2, p.r1, p.r2, b.normal(), b.t1(), b.theta(), b.last_distance(),
          rest_length(b.reference_rest_length(), p)};
}

// The pair's kinematics against the stored state. advance = false: the stored state as it is
// (no increment; dt ignored), for output and setup passes.
inline Kinematics kinematics(ConstBondView b, const Pair& p, double dt, bool advance) {
  Gate one_bond;  // (every branch taken as it comes)
  return kinematics_of<double>(step_inputs(b, p), dt, advance, one_bond);
}

}  // namespace fj::law
