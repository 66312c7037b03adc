// The intact path of the flat-joint law on any number type (law/number.inl): the closed-form
// screen, the interface sums and their forces on the two bodies. No include guard: included inside
// a namespace by law/intact.h, and again inside the avx2 region of flatjoint_batch.cpp.
//
// While no element has failed, every element follows the linear law, so the element sums reduce to
// the layout's totals (exact; docs/cohesion_flatjoint.md, "Intact bonds in closed form"), and a
// conservative bound on the most loaded element decides whether the element loop is needed at all.
// P is any type with members kn, ks, rb, tan_phi of type T (BondParams for one bond).

template <class T>
struct IntactOf {
  T ux, uy;  // accumulated tangential displacement after this update, local frame [m]
  T bx, by;  // B = R_b (-theta_2, theta_1): opening gradient on the unit disc [m]
  T t;       // R_b theta_t: twist displacement at unit radius [m]
};

template <class T, class P>
FJ_LAW_INLINE IntactOf<T> intact_of(const T& slip_x, const T& slip_y, const KinematicsOf<T>& k, const P& bp) {
  IntactOf<T> in;
  in.ux = slip_x + k.du_x;
  in.uy = slip_y + k.du_y;
  in.bx = -k.theta.y() * bp.rb;
  in.by = k.theta.x() * bp.rb;
  in.t = k.theta.z() * bp.rb;
  return in;
}

// Whether no element can reach the envelope in this update: upper bounds of every element's normal
// stress, k_n (dn + |B| c_max), and shear stress, k_s (|U| + |T| c_max), inside the envelope
// (c_max: the layout's largest centroid radius). Double: a truth value; lanes: a mask.
template <class T, class P>
FJ_LAW_INLINE auto intact_safe(const IntactOf<T>& in, const KinematicsOf<T>& k, const P& bp, const T& tensile, const T& cohesion,
                 double cmax) {
  const T sigma_max = bp.kn * (k.dn + sqrt(in.bx * in.bx + in.by * in.by) * cmax);
  const T tau_max = bp.ks * (sqrt(in.ux * in.ux + in.uy * in.uy) + fabs(in.t) * cmax);
  return inside_envelope<T>(sigma_max, tau_max, tensile, cohesion, bp.tan_phi);
}

// Sums of the element forces and moments of a bond, in the interface frame (value-initialise for zeros).
template <class T>
struct InterfaceSumsOf {
  T fn;        // sum of element normal forces, tension positive [N]
  T qx, qy;    // first moment of the normal forces, int sigma rho dA [N m]
  T fsx, fsy;  // shear force on body 2 [N]
  T twist;     // twisting moment on body 2 [N m]
};

template <class T, class P>
FJ_LAW_INLINE InterfaceSumsOf<T> intact_sums(const KinematicsOf<T>& k, const P& bp, const Layout& layout, const IntactOf<T>& in) {
  const T rb = bp.rb, rb2 = rb * rb, dn = k.dn;
  const double sx = layout.first_moment().x(), sy = layout.first_moment().y(), a = layout.area();
  InterfaceSumsOf<T> r;
  // element normal forces and moments: k_n R_b^2 (A dn + B.S), k_n R_b^3 (dn S + I B)
  r.fn = bp.kn * rb2 * (a * dn + in.bx * sx + in.by * sy);
  r.qx = bp.kn * rb2 * rb * (dn * sx + layout.ixx() * in.bx + layout.ixy() * in.by);
  r.qy = bp.kn * rb2 * rb * (dn * sy + layout.ixy() * in.bx + layout.iyy() * in.by);
  // element shear forces -k_s R_b^2 a_e (U + T n x c_e), summed, and their twisting moment
  r.fsx = -bp.ks * rb2 * (a * in.ux - in.t * sy);
  r.fsy = -bp.ks * rb2 * (a * in.uy + in.t * sx);
  r.twist = -bp.ks * rb2 * rb * (sx * in.uy - sy * in.ux + in.t * layout.lumped_polar_moment());
  return r;
}

// Sub-model 5: the interface sums as forces and moments on the two bodies (global frame).
template <class T>
struct ForcesOf {
  V3<T> force1, torque1;  // on body 1 (torque about its centre)
  V3<T> force2, torque2;  // on body 2
  V3<T> moment2;          // moment on body 2 about the interface centre
};

template <class T>
FJ_LAW_INLINE ForcesOf<T> forces_of(const KinematicsOf<T>& k, const InterfaceSumsOf<T>& s) {
  const FrameOf<T>& f = k.f;
  ForcesOf<T> r;
  r.force2 = (-s.fn * f.n + s.fsx * f.t1) + s.fsy * f.t2;
  r.moment2 = (-s.qy * f.t1 + s.qx * f.t2) + s.twist * f.n;
  r.force1 = -r.force2;
  r.torque2 = r.moment2 + cross(V3<T>(-k.c2 * f.n), r.force2);
  r.torque1 = -r.moment2 + cross(V3<T>(k.c1 * f.n), r.force1);
  return r;
}
