// advance_lanes(): up to four intact bonds advanced side by side, bit for bit as advance() would.
//
// A bond's step is a chain of dependent latencies (square roots, divisions, the frame's turn), so
// one bond at a time leaves most of the core idle. Here the law's own templates (law/*.inl: the
// kinematics, the intact screen, the sums and the forces) run on four lanes at once, the number
// type `Lanes` of simd/lanes.h, each lane the same IEEE operation in the same order as for one
// bond, so the results are identical to the last bit (tests/kernel/test_batch.cpp) while the
// lanes' chains overlap. Lanes the one-bond code would take down another branch (an element may
// fail, a turn of 1e-3 rad or more per step, a half turn of the normal) are left for advance():
// nothing of theirs is written.
//
// No include guard: flatjoint_batch.cpp includes it once per instruction set, each time in a
// namespace of its own that names `Lanes`, `make_lanes(a, b, c, d)` (the four lanes) and `law` (the
// namespace the law's templates were compiled in for that instruction set).

// the lanes of a vector, a value and a parameter per lane (lanes beyond n repeat lane 0)
template <class F>
law::Lanes3<Lanes> gather3(F f) {
  const Vec3 a = f(0), b = f(1), c = f(2), d = f(3);
  return {make_lanes(a.x(), b.x(), c.x(), d.x()), make_lanes(a.y(), b.y(), c.y(), d.y()),
          make_lanes(a.z(), b.z(), c.z(), d.z())};
}
template <class F>
Lanes gather(F f) {
  return make_lanes(f(0), f(1), f(2), f(3));
}
inline Vec3 get(const law::Lanes3<Lanes>& v, int l) { return Vec3(lane(v.x(), l), lane(v.y(), l), lane(v.z(), l)); }

// what the intact law reads of BondParams, per lane
struct LaneParams {
  Lanes kn, ks, rb, tan_phi;
};

unsigned advance_lanes(const BondView* b, const Pair* p, const BondParams* bp, int n, const Layout& layout,
                       double dt, Result* r) {
  if (n <= 0) return 0;
  auto k = [n](int l) { return l < n ? l : 0; };
  law::StepInputs<Lanes> in;
  in.x1 = gather3([&](int l) { return p[k(l)].x1; });
  in.x2 = gather3([&](int l) { return p[k(l)].x2; });
  in.w1 = gather3([&](int l) { return p[k(l)].w1; });
  in.w2 = gather3([&](int l) { return p[k(l)].w2; });
  in.r1 = gather([&](int l) { return p[k(l)].r1; });
  in.r2 = gather([&](int l) { return p[k(l)].r2; });
  in.n_old = gather3([&](int l) { return b[k(l)].normal(); });
  in.t1_old = gather3([&](int l) { return b[k(l)].t1(); });
  in.theta_old = gather3([&](int l) { return b[k(l)].theta(); });
  in.dist_prev = gather([&](int l) { return b[k(l)].last_distance(); });
  in.rest = gather([&](int l) { return law::rest_length(b[k(l)].reference_rest_length(), p[k(l)]); });
  const LaneParams lp{gather([&](int l) { return bp[k(l)].kn; }), gather([&](int l) { return bp[k(l)].ks; }),
                      gather([&](int l) { return bp[k(l)].rb; }), gather([&](int l) { return bp[k(l)].tan_phi; })};
  const Lanes slip_x = gather([&](int l) { return b[k(l)].slip().x(); });
  const Lanes slip_y = gather([&](int l) { return b[k(l)].slip().y(); });
  const Lanes tensile = gather([&](int l) { return b[k(l)].tensile_strength(); });
  const Lanes cohesion = gather([&](int l) { return b[k(l)].cohesion(); });
  unsigned eligible = 0;
  for (int l = 0; l < n; ++l) eligible |= (b[l].intact() ? 1u : 0u) << l;

  // the law's intact path: kinematics, screen, sums, forces (as advance() takes it for one bond)
  law::Gate gate;
  const law::KinematicsOf<Lanes> km = law::kinematics_of<Lanes>(in, dt, true, gate);
  const law::IntactOf<Lanes> it = law::intact_of<Lanes>(slip_x, slip_y, km, lp);
  gate.require(law::intact_safe<Lanes>(it, km, lp, tensile, cohesion, layout.max_centroid_radius()));
  eligible &= gate.ok;
  const law::InterfaceSumsOf<Lanes> sums = law::intact_sums<Lanes>(km, lp, layout, it);
  const law::ForcesOf<Lanes> f = law::forces_of<Lanes>(km, sums);
  const Lanes motion = km.moved + lp.rb * km.turned;

  // scatter and commit (as fj::commit for an intact bond: frame, theta, distance, slip) the eligible lanes
  for (int l = 0; l < n; ++l) {
    if (!((eligible >> l) & 1u)) continue;
    Result& o = r[l];
    o = Result();
    o.force1 = get(f.force1, l);
    o.force2 = get(f.force2, l);
    o.torque1 = get(f.torque1, l);
    o.torque2 = get(f.torque2, l);
    o.moment2 = get(f.moment2, l);
    o.normal_force = lane(sums.fn, l);
    o.gap = lane(km.gap, l);
    o.motion = lane(motion, l);
    b[l].set_frame(get(km.f.t1, l), get(km.f.n, l), get(km.theta, l), lane(km.dist, l));
    b[l].set_slip(lane(it.ux, l), lane(it.uy, l));
  }
  return eligible;
}
