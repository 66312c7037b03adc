#include "conduction.h"

#include "law/element.h"
#include "law/kinematics.h"

namespace fj {

double conducting_area(ConstBondView b, const Pair& p, const BondParams& bp, const Layout& layout,
                       double crack_factor) {
  const double rb2 = bp.rb * bp.rb;
  if (b.intact()) return rb2 * layout.area();
  const law::Kinematics k = law::kinematics(b, p, 0.0, false);
  const law::Deformation d{k.dn, -k.theta.y() * bp.rb, k.theta.x() * bp.rb, 0, 0, 0};
  const double zero[2] = {0, 0};
  const std::uint32_t mt = b.tension_mask(), ms = b.shear_mask();
  const std::uint32_t separated = mt ^ ms, softening = mt & ms;  // (a softening element has both bits)
  double area = 0;
  for (int e = 0; e < layout.size(); ++e) {
    const Element& el = layout[e];
    const std::uint32_t bit = 1u << e;
    // the conducting share of the element: its bonded part, and its crack's closed faces x crack_factor
    const double cracked = (separated & bit) ? 1.0 : (softening & bit) ? b.damage(e, layout.size()) : 0.0;
    double share = 1 - cracked;
    if (cracked > 0 && crack_factor > 0) {
      const law::ElementTrial t = law::element_trial(el, bp, rb2, d, zero);  // the face's opening
      if (law::closed(t)) share += crack_factor * cracked;
    }
    area += share * el.area;
  }
  return rb2 * area;
}

}  // namespace fj
