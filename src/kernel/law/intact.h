// The closed-form intact screen of the flat-joint law: while no element has failed, every
// element follows the linear law, so the element sums reduce to the layout's totals (exact;
// docs/cohesion_flatjoint.md, "Intact bonds in closed form"), and a conservative bound on the
// most loaded element decides whether the element loop is needed at all.
#pragma once

#include <cmath>

#include "../bond_state.h"
#include "../pair.h"
#include "kinematics.h"

namespace fj::law {

struct Intact {
  double ux, uy;  // accumulated tangential displacement after this update, local frame [m]
  double bx, by;  // B = R_b (-theta_2, theta_1): opening gradient on the unit disc [m]
  double t;       // R_b theta_t: twist displacement at unit radius [m]
  bool safe;      // no element can reach the failure envelope in this update
};

// Upper bounds of every element's normal stress (k_n (dn + |B| c_max)) and shear stress
// (k_s (|U| + |T| c_max)) against the weakest point of the envelope they can reach.
inline Intact intact_state(ConstBondView b, const Kinematics& k, const BondParams& bp, const Layout& layout) {
  Intact in;
  const Vec2 u = b.slip();
  in.ux = u.x() + k.du.x();
  in.uy = u.y() + k.du.y();
  in.bx = -k.theta.y() * bp.rb;
  in.by = k.theta.x() * bp.rb;
  in.t = k.theta.z() * bp.rb;
  const double cmax = layout.max_centroid_radius();
  const double sigma_max = bp.kn * (k.dn + std::sqrt(in.bx * in.bx + in.by * in.by) * cmax);
  const double tau_max = bp.ks * (std::sqrt(in.ux * in.ux + in.uy * in.uy) + std::fabs(in.t) * cmax);
  in.safe = sigma_max < b.tensile_strength() && tau_max < b.cohesion() - sigma_max * bp.tan_phi;
  return in;
}

// Sums of the element forces and moments of an intact bond, in the interface frame.
struct InterfaceSums {
  double fn = 0;            // sum of element normal forces, tension positive [N]
  double qx = 0, qy = 0;    // first moment of the normal forces, int sigma rho dA [N m]
  double fsx = 0, fsy = 0;  // shear force on body 2 [N]
  double twist = 0;         // twisting moment on body 2 [N m]
};

inline InterfaceSums intact_sums(const Kinematics& k, const BondParams& bp, const Layout& layout, const Intact& in) {
  const double rb = bp.rb, rb2 = rb * rb, dn = k.dn;
  const Vec2& s = layout.first_moment();
  const double a = layout.area();
  InterfaceSums r;
  // element normal forces and moments: k_n R_b^2 (A dn + B.S), k_n R_b^3 (dn S + I B)
  r.fn = bp.kn * rb2 * (a * dn + in.bx * s.x() + in.by * s.y());
  r.qx = bp.kn * rb2 * rb * (dn * s.x() + layout.ixx() * in.bx + layout.ixy() * in.by);
  r.qy = bp.kn * rb2 * rb * (dn * s.y() + layout.ixy() * in.bx + layout.iyy() * in.by);
  // element shear forces -k_s R_b^2 a_e (U + T n x c_e), summed, and their twisting moment
  r.fsx = -bp.ks * rb2 * (a * in.ux - in.t * s.y());
  r.fsy = -bp.ks * rb2 * (a * in.uy + in.t * s.x());
  r.twist = -bp.ks * rb2 * rb * (s.x() * in.uy - s.y() * in.ux + in.t * layout.lumped_polar_moment());
  return r;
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
