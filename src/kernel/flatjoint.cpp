#include "flatjoint.h"

#include <algorithm>
#include <cmath>

#include "law/element.h"
#include "law/intact.h"
#include "law/kinematics.h"
#include "law/softening.h"
#include "law/thermal.h"

namespace fj {

namespace {

constexpr double kPi = 3.14159265358979323846;

using law::Frame;
using law::Kinematics;

// What one evaluation leaves for the commit: the element state when the element loop ran.
struct NewState {
  bool intact_on_entry;  // the slip U is the state (and advances)
  Vec2 slip;
  bool elements;         // the element loop ran: masks and element shears below are the state
  std::uint32_t tension_mask, shear_mask;
  bool softening;        // an element softened before or after the step: soft below is the state too
  double fs[2 * Layout::kMaxElements];
  double soft[3 * Layout::kMaxElements];  // damaged parts' shear forces (2 per element), then D per element
};

// Sub-model 5 (law/intact.inl): the interface sums as forces and moments on the two bodies.
void assemble(const Kinematics& k, const law::InterfaceSums& s, Result& r) {
  const law::ForcesOf<double> f = law::forces_of<double>(k, s);
  r.force1 = f.force1;
  r.torque1 = f.torque1;
  r.force2 = f.force2;
  r.torque2 = f.torque2;
  r.moment2 = f.moment2;
  r.normal_force = s.fn;
  r.gap = k.gap;
}

// How an element enters the interface sums after its step.
struct ElementOut {
  double weight = 1;       // of its normal force and moment from its linear opening field
  double contact = 0;      // of its closed crack faces' normal force at the centroid (softening pairs)
  double held_shear = -1;  // its shear strain energy when it is not that of its trial's force [J]
  bool state_set = false;  // its shear force state was set (else it is its trial's)
};

// The element loop of a bond that has, or may now get, damaged elements: trial forces, failure
// criterion, softening or post-failure law per element, summed into the interface forces.
class ElementLoop {
public:
  ElementLoop(ConstBondView b, const Kinematics& k, const BondParams& bp, const Layout& layout, const double* fs_before,
              NewState& s)
      : b_(b), bp_(bp), layout_(layout), fs_before_(fs_before), s_(s), n_(layout.size()),
        // opening field u(rho) = dn + b.rho with b = (-theta_2, theta_1) = n.(theta x rho) per unit rho;
        // elements are stored on the unit disc: rho = R_b rho_u, so B = R_b b acts on unit positions
        d_{k.dn, -k.theta.y() * bp.rb, k.theta.x() * bp.rb, k.du_x, k.du_y, k.dtwist * bp.rb},
        // the field at the step's start (its rest length taken as now): the softening's midpoint rule
        d0_{b.last_distance() - (k.dist - k.dn), -b.theta().y() * bp.rb, b.theta().x() * bp.rb, 0, 0, 0},
        mt_(b.tension_mask()), ms_(b.shear_mask()), softening_before_(mt_ & ms_), ten_(b.tensile_strength()),
        coh_(b.cohesion()),
        // elements of a pair with a fracture energy soften; without strength there is nothing to soften
        may_soften_(bp.soft && ten_ > 0 && coh_ > 0),
        scales_(may_soften_ || softening_before_ ? law::RayScales(bp.kn, bp.ks, ten_, coh_, bp.tan_phi, bp.rb)
                                                 : law::RayScales()) {}

  Result run(const Kinematics& k, bool with_energy) {
    const double rb = bp_.rb, rb2 = rb * rb, kq = bp_.kn * rb2 * rb;
    law::InterfaceSums sums{};
    for (int e = 0; e < n_; ++e) {
      const Element& el = layout_[e];
      const std::uint32_t bit = 1u << e;
      law::ElementTrial t = law::element_trial(el, bp_, rb2, d_, fs_before_ + 2 * e);
      s_.soft[2 * e] = s_.soft[2 * e + 1] = s_.soft[2 * n_ + e] = 0;
      const bool bonded = !((mt_ | ms_) & bit), softening = (mt_ & ms_) & bit;
      const law::Failure f = bonded ? law::failure_mode(t, bp_, ten_, coh_) : law::Failure::kNone;
      ElementOut o;
      if ((f != law::Failure::kNone && may_soften_) || softening) o = soften(e, t, bonded);
      else if (f != law::Failure::kNone) o = fail(e, t, f);
      else if (!bonded) o = failed(e, t);
      if (!o.state_set) {
        s_.fs[2 * e] = t.fsx;
        s_.fs[2 * e + 1] = t.fsy;
      }
      if (o.weight > 0) {
        sums.fn += o.weight * t.fn;
        // Q = int sigma rho dA = k_n (dn S + I b), exact for the linear field (docs/cohesion_flatjoint.md)
        sums.qx += o.weight * (kq * (d_.dn * el.first_moment.x() + el.ixx * d_.bx + el.ixy * d_.by));
        sums.qy += o.weight * (kq * (d_.dn * el.first_moment.y() + el.ixy * d_.bx + el.iyy * d_.by));
      }
      if (o.contact > 0) {  // closed crack faces of a softening pair: k_n A u_c at the centroid
        sums.fn += o.contact * t.fn;
        sums.qx += o.contact * (kq * t.u_c * el.first_moment.x());
        sums.qy += o.contact * (kq * t.u_c * el.first_moment.y());
      }
      if (with_energy)
        r_.stored += (o.weight > 0 ? o.weight * law::element_energy(el, rb, bp_, d_.dn, d_.bx, d_.by, 0, 0) : 0.0) +
                     (o.contact > 0 ? o.contact * 0.5 * t.fn * t.u_c : 0.0) +
                     (o.held_shear >= 0 ? o.held_shear : law::shear_energy(t, bp_));
      sums.fsx += t.fsx;
      sums.fsy += t.fsy;
      sums.twist += rb * (el.centroid.x() * t.fsy - el.centroid.y() * t.fsx);
    }
    s_.elements = true;
    s_.tension_mask = mt_;
    s_.shear_mask = ms_;
    s_.softening = (softening_before_ | (mt_ & ms_)) != 0;
    assemble(k, sums, r_);
    return r_;
  }

private:
  // A bonded element that reached the envelope, brittle: it fails in mode f (seed D3.1 Fig. 2).
  ElementOut fail(int e, law::ElementTrial& t, law::Failure f) {
    const Element& el = layout_[e];
    const double before = law::element_energy(el, bp_.rb, bp_, d_.dn, d_.bx, d_.by, t.fsx, t.fsy);
    (f == law::Failure::kTension ? mt_ : ms_) |= 1u << e;
    ++(f == law::Failure::kTension ? r_.new_tension : r_.new_shear);
    ElementOut o;
    o.weight = law::fail(t, f, bp_) ? 1 : 0;
    const double after = o.weight ? law::element_energy(el, bp_.rb, bp_, d_.dn, d_.bx, d_.by, t.fsx, t.fsy)
                                  : law::shear_energy(t, bp_);
    r_.released += before - after;
    (f == law::Failure::kTension ? r_.fracture_I : r_.fracture_II) += before - after;
    return o;
  }

  // A failed (separated) element: open, no force; closed, Coulomb friction |fs| <= mu |fn|.
  ElementOut failed(int e, law::ElementTrial& t) {
    ElementOut o;
    const double trial_x = t.fsx, trial_y = t.fsy;
    double slide = 0;
    if (!law::closed(t)) {
      o.weight = 0;
      law::open_joint(t);
    } else {
      slide = law::coulomb_slide(t, bp_);
    }
    if (!bp_.soft) {
      r_.friction += slide;
    } else {  // a softening pair: its faces touch at the centroid, its friction is the step's work
      if (o.weight > 0) o.weight = 0, o.contact = 1;
      r_.friction += law::friction_work(fs_before_[2 * e], fs_before_[2 * e + 1], trial_x, trial_y, t.fsx, t.fsy,
                                        bp_.ks * t.area);
    }
    return o;
  }

  // A softening element, or a bonded one of a softening pair that reached the envelope (law/softening.h).
  ElementOut soften(int e, law::ElementTrial& t, bool bonded) {
    const Element& el = layout_[e];
    const std::uint32_t bit = 1u << e;
    const double d_old = bonded ? 0.0 : b_.damage(e, n_);
    auto before = [&] {  // (only when the damage grows)
      law::PartBefore p;
      const double u_before = d0_.dn + d0_.bx * el.centroid.x() + d0_.by * el.centroid.y();
      const double* fb = fs_before_ + 2 * e;
      p.sigma = bp_.kn * u_before;
      p.tau = std::sqrt(fb[0] * fb[0] + fb[1] * fb[1]) / t.area;
      p.own_bending = law::element_energy(el, bp_.rb, bp_, d0_.dn, d0_.bx, d0_.by, 0, 0) -
                      0.5 * bp_.kn * t.area * u_before * u_before;
      p.own_bending_now = law::element_energy(el, bp_.rb, bp_, d_.dn, d_.bx, d_.by, 0, 0) - 0.5 * t.fn * t.u_c;
      return p;
    };
    const law::SoftStep st =
        law::soften(t, scales_.inv_rb2 * el.inv_area, d_old, b_.damaged_shears(n_) + 2 * e, bp_, scales_, before);
    r_.snap_back += st.snap_back;
    r_.fracture_I += st.fracture_I;
    r_.fracture_II += st.fracture_II;
    r_.released += st.fracture_I + st.fracture_II;
    r_.friction += st.friction;
    ElementOut o;
    if (!(st.damage > 0)) return o;  // an onset a round-off short of the envelope stays bonded and elastic
    if (st.damage >= 1) {            // separated: a failed element of the mode of its ray's branch
      (st.tension ? mt_ : ms_) |= bit;
      (st.tension ? ms_ : mt_) &= ~bit;
      ++(st.tension ? r_.new_tension : r_.new_shear);
    } else {
      if (bonded) ++r_.new_softening;
      mt_ |= bit;
      ms_ |= bit;
      s_.soft[2 * e] = st.fdx;
      s_.soft[2 * e + 1] = st.fdy;
      s_.soft[2 * n_ + e] = st.damage;
      o.held_shear = (1 - st.damage) * law::shear_energy(t, bp_) +
                     st.damage * 0.5 * (st.fdx * st.fdx + st.fdy * st.fdy) / (bp_.ks * t.area);
    }
    // the undamaged part (1 - D) keeps the linear field; the damaged part's closed faces touch at the centroid
    o.weight = st.damage >= 1 ? 0.0 : 1 - st.damage;
    o.contact = law::closed(t) ? std::min(st.damage, 1.0) : 0.0;
    // the state: the undamaged part's shear force while softening, the damaged part's once separated
    s_.fs[2 * e] = st.damage >= 1 ? st.fdx : t.fsx;
    s_.fs[2 * e + 1] = st.damage >= 1 ? st.fdy : t.fsy;
    o.state_set = true;
    t.fsx = st.fsx;
    t.fsy = st.fsy;
    return o;
  }

  ConstBondView b_;
  const BondParams& bp_;
  const Layout& layout_;
  const double* fs_before_;
  NewState& s_;
  const int n_;
  const law::Deformation d_, d0_;
  std::uint32_t mt_, ms_;
  const std::uint32_t softening_before_;
  const double ten_, coh_;
  const bool may_soften_;
  const law::RayScales scales_;
  Result r_;
};

Result element_loop(ConstBondView b, const Kinematics& k, const BondParams& bp, const Layout& layout,
                    const double* fs_before, bool with_energy, NewState& s) {
  return ElementLoop(b, k, bp, layout, fs_before, s).run(k, with_energy);
}

// The bond's response to kinematics k, and the state it leaves in s.
Result respond(ConstBondView b, const Kinematics& k, const BondParams& bp, const Layout& layout, bool with_energy,
               NewState& s) {
  s.intact_on_entry = b.intact();
  s.elements = false;
  if (!s.intact_on_entry) return element_loop(b, k, bp, layout, b.element_shears(), with_energy, s);
  const law::Intact in = law::intact_state(b, k, bp, layout);
  s.slip = Vec2(in.ux, in.uy);
  if (in.safe) {
    Result r;
    assemble(k, law::intact_sums(k, bp, layout, in), r);
    if (with_energy) r.stored = law::intact_energy(k, bp, layout, in);
    return r;
  }
  double derived[2 * Layout::kMaxElements];  // an element may fail: run the element loop
  law::element_shears_of_intact(b, bp, layout, derived);
  return element_loop(b, k, bp, layout, derived, with_energy, s);
}

// The one place a bond's state changes in a step.
void commit(BondView b, const Kinematics& k, const NewState& s, const Result& r, int n_elements, long step) {
  b.set_frame(k.f.t1, k.f.n, k.theta, k.dist);
  if (s.intact_on_entry) b.set_slip(s.slip.x(), s.slip.y());  // the slip advances while intact
  if (!s.elements) return;
  if (r.new_tension + r.new_shear + r.new_softening > 0) b.record_failure(step);
  b.set_masks(s.tension_mask, s.shear_mask);
  b.set_element_shears(s.fs, n_elements);
  if (s.softening) b.set_softening(s.soft, n_elements);
}

// Marks every still-bonded or softening element failed (separated) in tension; returns how many.
int fail_remaining_in_tension(BondView b, const Layout& layout, long step) {
  std::uint32_t mt = b.tension_mask(), ms = b.shear_mask();
  int n = 0;
  for (int e = 0; e < layout.size(); ++e) {
    const std::uint32_t bit = 1u << e;
    if ((mt ^ ms) & bit) continue;  // separated already
    mt |= bit;
    ms &= ~bit;
    ++n;
    b.set_element_shear(e, 0, 0);
  }
  b.set_masks(mt, ms);
  if (n > 0) b.record_failure(step);
  return n;
}

}  // namespace

// ------------------------------------------------------------------ parameters

BondParams make_params(const Material& m, double r1, double r2) {
  return make_params(m, tan_friction_angle(m), r1, r2);
}

BondParams make_params(const Material& m, double tan_phi, double r1, double r2) {
  const double kn = law::normal_stiffness(m.emod, r1, r2);
  return make_params(m, tan_phi, r1, r2, kn, law::shear_stiffness(kn, m.kratio));
}

Stiffness bond_stiffness(const BondParams& bp, double lever) {
  const double a = kPi * bp.rb * bp.rb;
  const double i = kPi * std::pow(bp.rb, 4) / 4.0;  // disc second moment
  const double j = 2.0 * i;                          // disc polar moment
  return {(bp.kn + bp.ks) * a, bp.ks * a * lever * lever + std::max(bp.kn * i, bp.ks * j)};
}

// ------------------------------------------------------------------ bond life

bool within_installation_gap(const Pair& p, double gap) {
  return (p.x2 - p.x1).norm() - p.r1 - p.r2 <= gap;
}

void install(BondView b, const Layout& layout, const Pair& p, double tensile, double cohesion) {
  b.clear(layout);
  const Vec3 d = p.x2 - p.x1;
  const double dist = d.norm();
  const Vec3 n = d / dist;
  int axis = 0;  // the global axis least aligned with n gives a well-conditioned t1
  n.cwiseAbs().minCoeff(&axis);
  const Frame f = law::orthonormal(Vec3::Unit(axis), n);
  b.install(law::reference_rest_length(dist, p), dist, f.t1, n, tensile, cohesion);
}

Result advance(BondView b, const Pair& p, const BondParams& bp, const Layout& layout, double dt, long step,
               Energy energy) {
  const Kinematics k = law::kinematics(b, p, dt, true);
  NewState s;
  Result r = respond(b, k, bp, layout, energy == Energy::kCompute, s);
  r.motion = k.moved + bp.rb * k.turned;
  commit(b, k, s, r, layout.size(), step);
  return r;
}

Result evaluate(ConstBondView b, const Pair& p, const BondParams& bp, const Layout& layout) {
  const Kinematics k = law::kinematics(b, p, 0.0, false);
  NewState s;
  return respond(b, k, bp, layout, true, s);
}

Result break_remaining(BondView b, const Pair& p, const BondParams& bp, const Layout& layout, long step) {
  const Result before = evaluate(b, p, bp, layout);
  const int n = fail_remaining_in_tension(b, layout, step);
  Result after = evaluate(b, p, bp, layout);
  after.new_tension = n;
  after.released = before.stored - after.stored;
  after.fracture_I = after.released;  // (opened past the range: mode I)
  return after;
}

Result retire(BondView b, const BondParams& bp, const Layout& layout, long step) {
  // the pair as it was at the bond's last update: separation kDistPrev along the stored normal
  Pair last;
  last.x1 = Vec3::Zero();
  last.x2 = b.last_distance() * b.normal();
  last.w1 = last.w2 = Vec3::Zero();
  last.r1 = last.r2 = 0.5 * b.reference_rest_length();  // radii enter only the levers, not the energy
  const Result held = evaluate(b, last, bp, layout);
  Result r;
  r.new_tension = fail_remaining_in_tension(b, layout, step);
  r.released = held.stored;  // out of range, every face is open: all it held is released
  r.fracture_I = r.released;
  b.forget();
  return r;
}

}  // namespace fj
