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
  bool softening;        // soft below is the state too (an element softened before or after the step, or a
                         // softening pair's first step through the element loop)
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

// The element loop of a bond that has, or may now get, damaged elements: trial forces, failure
// criterion, softening or post-failure law per element, summed into the interface forces. (One
// function on locals: as a class whose methods share members it ran 10-50 % slower, the members
// reloaded after every store: bench/kernel_bench.cpp.)
Result element_loop(ConstBondView b, const Kinematics& k, const BondParams& bp, const Layout& layout,
                    const double* fs_before, bool with_energy, NewState& s) {
  const double rb = bp.rb, rb2 = rb * rb;
  // opening field u(rho) = dn + b.rho with b = (-theta_2, theta_1) = n.(theta x rho) per unit rho;
  // elements are stored on the unit disc: rho = R_b rho_u, so B = R_b b acts on unit positions
  const law::Deformation d{k.dn, -k.theta.y() * rb, k.theta.x() * rb, k.du_x, k.du_y, k.dtwist * rb};
  std::uint32_t mt = b.tension_mask(), ms = b.shear_mask();
  const std::uint32_t softening_before = mt & ms;
  const double ten = b.tensile_strength(), coh = b.cohesion();
  // elements of a pair with a fracture energy soften; without strength there is nothing to soften
  const bool may_soften = bp.soft && ten > 0 && coh > 0;
  const law::RayScales scales = may_soften || softening_before ? law::RayScales(bp.kn, bp.ks, ten, coh, bp.tan_phi, rb)
                                                               : law::RayScales();
  const int n = layout.size();
  const double kq = bp.kn * rb2 * rb;
  // the opening field at the step's start (its rest length taken as now): for the softening's midpoint rule
  const law::Deformation d0{b.last_distance() - (k.dist - k.dn), -b.theta().y() * rb, b.theta().x() * rb, 0, 0, 0};
  law::InterfaceSums sums{};
  Result r;
  for (int e = 0; e < n; ++e) {
    const Element& el = layout[e];
    const std::uint32_t bit = 1u << e;
    law::ElementTrial t = law::element_trial(el, bp, rb2, d, fs_before + 2 * e);
    double weight = 1;   // of the element's normal force and moment from its linear opening field
    double contact = 0;  // of its closed crack faces' normal force at the centroid (softening pairs)
    double held_shear = -1;  // the element's shear strain energy when it is not that of t's force [J]
    s.soft[2 * e] = s.soft[2 * e + 1] = s.soft[2 * n + e] = 0;
    const bool bonded = !((mt | ms) & bit), softening = (mt & ms) & bit;
    law::Failure f = bonded ? law::failure_mode(t, bp, ten, coh) : law::Failure::kNone;
    if ((bonded && f != law::Failure::kNone && may_soften) || softening) {  // softening, or its onset
      const double d_old = softening ? b.damage(e, n) : 0.0;
      auto before = [&] {  // (only when the damage grows)
        law::PartBefore p;
        const double u_before = d0.dn + d0.bx * el.centroid.x() + d0.by * el.centroid.y();
        p.sigma = bp.kn * u_before;
        p.tau = std::sqrt(fs_before[2 * e] * fs_before[2 * e] + fs_before[2 * e + 1] * fs_before[2 * e + 1]) *
                scales.inv_rb2 * el.inv_area;
        p.own_bending =
            law::element_energy(el, rb, bp, d0.dn, d0.bx, d0.by, 0, 0) - 0.5 * bp.kn * t.area * u_before * u_before;
        p.own_bending_now = law::element_energy(el, rb, bp, d.dn, d.bx, d.by, 0, 0) - 0.5 * t.fn * t.u_c;
        return p;
      };
      const law::SoftStep st =
          law::soften(t, scales.inv_rb2 * el.inv_area, d_old, b.damaged_shears(n) + 2 * e, bp, scales, before);
      r.snap_back += st.snap_back;
      r.fracture_I += st.fracture_I;
      r.fracture_II += st.fracture_II;
      r.released += st.fracture_I + st.fracture_II;
      r.friction += st.friction;
      if (st.damage >= 1) {  // separated: a failed element of the mode of its ray's branch
        if (st.tension) {
          mt |= bit;
          ms &= ~bit;
          ++r.new_tension;
        } else {
          ms |= bit;
          mt &= ~bit;
          ++r.new_shear;
        }
      } else if (st.damage > 0) {
        if (bonded) ++r.new_softening;
        mt |= bit;
        ms |= bit;
        s.soft[2 * e] = st.fdx;
        s.soft[2 * e + 1] = st.fdy;
        s.soft[2 * n + e] = st.damage;
        if (with_energy)
          held_shear = (1 - st.damage) * law::shear_energy(t, bp) +
                       st.damage * 0.5 * (st.fdx * st.fdx + st.fdy * st.fdy) / (bp.ks * t.area);
      }
      if (st.damage > 0) {  // (an onset a round-off short of the envelope stays bonded and elastic)
        // the undamaged part (1 - D) keeps the linear field; the damaged part's closed faces touch at the centroid
        weight = st.damage >= 1 ? 0.0 : 1 - st.damage;
        contact = law::closed(t) ? std::min(st.damage, 1.0) : 0.0;
        // the state: the undamaged part's shear force while softening, the damaged part's once separated
        s.fs[2 * e] = st.damage >= 1 ? st.fdx : t.fsx;
        s.fs[2 * e + 1] = st.damage >= 1 ? st.fdy : t.fsy;
        t.fsx = st.fsx;
        t.fsy = st.fsy;
      } else {
        s.fs[2 * e] = t.fsx;
        s.fs[2 * e + 1] = t.fsy;
      }
    } else {
      if (f != law::Failure::kNone) {  // bonded, brittle: the truncated Mohr-Coulomb check failed it
        const double before = law::element_energy(el, rb, bp, d.dn, d.bx, d.by, t.fsx, t.fsy);
        if (f == law::Failure::kTension) {
          mt |= bit;
          ++r.new_tension;
        } else {
          ms |= bit;
          ++r.new_shear;
        }
        weight = law::fail(t, f, bp) ? 1 : 0;
        if (weight > 0 && bp.soft) weight = 0, contact = 1;  // (a softening pair's closed faces: at the centroid)
        const double after = weight    ? law::element_energy(el, rb, bp, d.dn, d.bx, d.by, t.fsx, t.fsy)
                             : contact ? 0.5 * t.fn * t.u_c + law::shear_energy(t, bp)
                                       : law::shear_energy(t, bp);
        r.released += before - after;
        (f == law::Failure::kTension ? r.fracture_I : r.fracture_II) += before - after;
      } else if (!bonded) {  // failed: open, no force; closed, Coulomb friction |fs| <= mu |fn|
        const double trial_x = t.fsx, trial_y = t.fsy;
        double slide = 0;
        if (!law::closed(t)) {
          weight = 0;
          law::open_joint(t);
        } else {
          slide = law::coulomb_slide(t, bp);
        }
        if (!bp.soft) {
          r.friction += slide;
        } else {  // a softening pair: its faces touch at the centroid, its friction is the step's work
          if (weight > 0) weight = 0, contact = 1;
          r.friction += law::friction_work(fs_before[2 * e], fs_before[2 * e + 1], trial_x, trial_y, t.fsx, t.fsy,
                                           bp.ks * t.area);
        }
      }
      s.fs[2 * e] = t.fsx;
      s.fs[2 * e + 1] = t.fsy;
    }
    if (weight > 0) {
      sums.fn += weight * t.fn;
      // Q = int sigma rho dA = k_n (dn S + I b), exact for the linear field (docs/cohesion_flatjoint.md)
      sums.qx += weight * (kq * (d.dn * el.first_moment.x() + el.ixx * d.bx + el.ixy * d.by));
      sums.qy += weight * (kq * (d.dn * el.first_moment.y() + el.ixy * d.bx + el.iyy * d.by));
    }
    if (contact > 0) {  // closed crack faces of a softening pair: k_n A u_c at the centroid
      sums.fn += contact * t.fn;
      sums.qx += contact * (kq * t.u_c * el.first_moment.x());
      sums.qy += contact * (kq * t.u_c * el.first_moment.y());
    }
    if (with_energy)
      r.stored += (weight > 0 ? weight * law::element_energy(el, rb, bp, d.dn, d.bx, d.by, 0, 0) : 0.0) +
                  (contact > 0 ? contact * 0.5 * t.fn * t.u_c : 0.0) +
                  (held_shear >= 0 ? held_shear : law::shear_energy(t, bp));
    sums.fsx += t.fsx;
    sums.fsy += t.fsy;
    sums.twist += rb * (el.centroid.x() * t.fsy - el.centroid.y() * t.fsx);
  }
  s.elements = true;
  s.tension_mask = mt;
  s.shear_mask = ms;
  // (a softening pair's first damage writes its softening block too, zeros for separated elements: no
  // stale values in it, whatever bond was stepped before)
  s.softening = (softening_before | (mt & ms)) != 0 || (s.intact_on_entry && bp.soft);
  assemble(k, sums, r);
  return r;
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

Result retire(BondView b, const Pair& now, const BondParams& bp, const Layout& layout, long step) {
  // the pair as it was at the bond's last update: separation kDistPrev along the stored normal, with
  // the radii and thermal strains it has (they set a heated bond's rest length, law/thermal.h)
  Pair last = now;
  last.x1 = Vec3::Zero();
  last.x2 = b.last_distance() * b.normal();
  last.w1 = last.w2 = Vec3::Zero();
  const Result held = evaluate(b, last, bp, layout);
  Result r;
  r.new_tension = fail_remaining_in_tension(b, layout, step);
  r.released = held.stored;  // out of range, every face is open: all it held is released
  r.fracture_I = r.released;
  b.forget();
  return r;
}

}  // namespace fj
