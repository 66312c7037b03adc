// The closed-form intact screen of the flat-joint law, for one bond: the formulas are
// law/intact.inl, templates on the number type that the batched kernel runs on four bonds at once
// (flatjoint_batch.cpp); this header gives them a bond's stored state, and adds the closed-form
// energy and the element shears an intact bond hands to the element loop.
#pragma once

#include <cmath>

#include "../bond_state.h"
#include "../pair.h"
#include "element.h"
#include "kinematics.h"

namespace fj::law {
#include "intact.inl"

using InterfaceSums = InterfaceSumsOf<double>;

struct Intact : IntactOf<double> {
  bool safe;  // no element can reach the failure envelope in this update
};

inline Intact intact_state(ConstBondView b, const Kinematics& k, const BondParams& bp, const Layout& layout) {
  Intact in;
  const Vec2 u = b.slip();
  static_cast<IntactOf<double>&>(in) = intact_of<double>(u.x(), u.y(), k, bp);
  in.safe = intact_safe<double>(in, k, bp, b.tensile_strength(), b.cohesion(), layout.max_centroid_radius());
  return in;
}

// Strain energy of an intact bond: the element energies summed in closed form.
inline double intact_energy(const Kinematics& k, const BondParams& bp, const Layout& layout, const Intact& in) {
  const double rb2 = bp.rb * bp.rb, dn = k.dn;
  const Vec2& s = layout.first_moment();
  const double a = layout.area();
  const double ib = in.bx * (layout.ixx() * in.bx + layout.ixy() * in.by) +
                    in.by * (layout.ixy() * in.bx + layout.iyy() * in.by);
  return 0.5 * bp.kn * rb2 * (a * dn * dn + 2 * dn * (in.bx * s.x() + in.by * s.y()) + ib) +
         0.5 * bp.ks * rb2 *
             (a * (in.ux * in.ux + in.uy * in.uy) + 2 * in.t * (in.uy * s.x() - in.ux * s.y()) +
              in.t * in.t * layout.lumped_polar_moment());
}

// Element shear forces of the stored intact state, -k_s A_e (U + R_b theta_t n x c_e), into fs:
// what the element loop starts from when an intact bond may fail in this update.
inline void element_shears_of_intact(ConstBondView b, const BondParams& bp, const Layout& layout, double* fs) {
  const double rb2 = bp.rb * bp.rb, t = b.theta().z() * bp.rb;
  const Vec2 u = b.slip();
  for (int e = 0; e < layout.size(); ++e) {
    const Element& el = layout[e];
    fs[2 * e] = -bp.ks * rb2 * el.area * (u.x() - t * el.centroid.y());
    fs[2 * e + 1] = -bp.ks * rb2 * el.area * (u.y() + t * el.centroid.x());
  }
}

}  // namespace fj::law
