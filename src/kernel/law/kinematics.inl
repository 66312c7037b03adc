// Sub-model 1 of the flat-joint law on any number type (law/number.inl): the kinematics of a bonded
// pair over one step. No include guard: included inside a namespace by law/kinematics.h, and again
// inside the avx2 region of flatjoint_batch.cpp. The interface frame (t1, t2, n) turns with the
// pair; the relative motion of the step is resolved in the mid-step frame (midpoint rule).

template <class T>
struct FrameOf {
  V3<T> t1, t2, n;
};

// Rotates v by the smallest rotation that maps unit vector a onto unit vector b (Rodrigues'
// formula). A half turn has no axis; one bond returns -v, lanes leave it (never reached in a step).
template <class T>
FJ_LAW_INLINE V3<T> rotate_between(const V3<T>& v, const V3<T>& a, const V3<T>& b, Gate& gate) {
  const V3<T> k = cross(a, b);
  const T c = dot(a, b);
  if constexpr (kOneBond<T>) {
    if (c <= -1.0 + 1e-12) return -v;
  } else {
    gate.require(c > -1.0 + 1e-12);
  }
  return (v * c + cross(k, v)) + k * (dot(k, v) / (1.0 + c));
}

// The frame of a t1 already within round-off of unit length and normal to n (the turned frame):
// one Newton step of 1/sqrt(|t|^2) instead of a square root and a division.
template <class T>
FJ_LAW_INLINE FrameOf<T> reorthonormal(const V3<T>& t1_turned, const V3<T>& n) {
  FrameOf<T> f;
  f.n = n;
  const V3<T> t = t1_turned - dot(t1_turned, n) * n;
  f.t1 = t * (1.5 - 0.5 * squared(t));
  f.t2 = cross(n, f.t1);
  return f;
}

// The interface frame halfway through a step, from the frames at its start (t1_old, n_old) and its
// end: normalised means of the axes, second-order accurate in the turn per step. The means of two
// unit vectors a turn phi apart have length 1 - O(phi^2): one Newton step of 1/sqrt(|v|^2)
// normalises them to O(phi^4), below round-off for the turns of a stable step.
template <class T>
FJ_LAW_INLINE FrameOf<T> mid_frame(const V3<T>& t1_old, const V3<T>& n_old, const FrameOf<T>& end) {
  V3<T> n = T(0.5) * (n_old + end.n);
  n = n * (1.5 - 0.5 * squared(n));
  return reorthonormal<T>(T(0.5) * (t1_old + end.t1), n);
}

// cos and sin of the frame's spin over a step, dphi: their series to dphi^4, exact in double below
// 1e-3 rad; one bond takes std::cos / std::sin above it, lanes leave such a turn.
template <class T>
FJ_LAW_INLINE void spin_turn(const T& dphi, T& c, T& s, Gate& gate) {
  const T p2 = dphi * dphi;
  if constexpr (kOneBond<T>) {
    if (!(std::fabs(dphi) < 1e-3)) {
      c = std::cos(dphi);
      s = std::sin(dphi);
      return;
    }
  } else {
    gate.require(fabs(dphi) < 1e-3);
  }
  c = 1.0 - 0.5 * p2 + p2 * p2 / 24.0;
  s = dphi * (1.0 - p2 / 6.0 + p2 * p2 / 120.0);
}

// What the kinematics needs: the pair now (canonical order, body 1 = lower tag) and the bond's
// stored frame, rotation, last centre distance and rest length now (law/thermal.h).
template <class T>
struct StepInputs {
  V3<T> x1, x2, w1, w2;
  T r1, r2;
  V3<T> n_old, t1_old, theta_old;
  T dist_prev, rest;
};

template <class T>
struct KinematicsOf {
  FrameOf<T> f;         // interface frame at the end of the step
  T dist, c1, c2;       // centre distance; interface centre's distance from centre 1 and 2
  T gap;                // surface gap dist - R1 - R2
  T dn;                 // normal opening at the centre, total: dist - rest length
  V3<T> theta;          // relative rotation in the new frame, after the increment
  T du_x, du_y;         // tangential relative displacement increment at the centre (t1, t2)
  T dtwist;             // twist increment
  T moved;              // |relative displacement of the interface centre| over the step [m] (0: not advanced)
  T turned;             // |relative rotation| over the step [rad] (0: not advanced)
  Vec2 du() const { return Vec2(du_x, du_y); }  // (one bond)
};

// (No default member initialisers in these templates: GCC would make their implicit constructors
// outside the avx2 region.)
// The pair's kinematics against the stored state. advance = false: the stored state as it is (no
// increment; dt ignored), for output and setup passes.
template <class T>
FJ_LAW_INLINE KinematicsOf<T> kinematics_of(const StepInputs<T>& in, double dt, bool advance, Gate& gate) {
  KinematicsOf<T> k;
  const V3<T> d = in.x2 - in.x1;
  k.dist = sqrt(squared(d));
  const V3<T> n = d / k.dist;
  V3<T> t1 = rotate_between<T>(in.t1_old, in.n_old, n, gate);
  if (advance) {
    // spin of the pair about the mid-step normal turns the frame (objectivity); the mean of the two
    // unit normals has unit length to O(turn angle^2), far below round-off per step
    const V3<T> n_mid = T(0.5) * (in.n_old + n);
    const T dphi = 0.5 * dot(V3<T>(in.w1 + in.w2), n_mid) * dt;
    T c, s;
    spin_turn<T>(dphi, c, s, gate);
    t1 = t1 * c + cross(n, t1) * s;
  }
  k.f = reorthonormal<T>(t1, n);
  k.c1 = 0.5 * (k.dist + in.r1 - in.r2);  // interface centre on the line of centres
  k.c2 = k.dist - k.c1;
  k.gap = k.dist - in.r1 - in.r2;
  k.dn = k.dist - in.rest;
  k.theta = in.theta_old;
  k.du_x = k.du_y = k.dtwist = k.moved = k.turned = T(0.0);
  if (advance) {
    // LIGGGHTS passes chord (half-step) velocities with end-of-step positions. A point at lever r on
    // a sphere turning by alpha = |w| dt moves by 2 tan(alpha/2) w_hat x r_mid, r_mid the mean of its
    // old and new positions (Cayley's midpoint form of a rotation): so the lever uses the mean
    // normal, unnormalised, and (2/alpha) tan(alpha/2) = 1 + alpha^2/12. A rigid rotation of the
    // pair then produces no slip, whatever the turn per step.
    const V3<T> n_avg = T(0.5) * (in.n_old + n);
    const T f1 = 1.0 + squared(in.w1) * dt * dt / 12.0;
    const T f2 = 1.0 + squared(in.w2) * dt * dt / 12.0;
    const V3<T> d_step = d - in.dist_prev * in.n_old;  // change of x2 - x1 over the step
    // the levers halfway through the step too: end-of-step levers leave a first-order error (w dt x
    // the change of the lever) in the work of a prestressed bond's shear force
    const T dist_mid = 0.5 * (k.dist + in.dist_prev);
    const T c1_mid = 0.5 * (dist_mid + in.r1 - in.r2), c2_mid = dist_mid - c1_mid;
    const V3<T> slip = d_step - T(dt) * cross(V3<T>((c2_mid * f2) * in.w2 + (c1_mid * f1) * in.w1), n_avg);
    const V3<T> dw = (in.w2 - in.w1) * T(dt);
    // the increments belong to the whole step: take their components in the mid-step frame
    // (midpoint rule, consistent with the Cayley-midpoint spins above), not in the end frame, whose
    // first-order error feeds energy into a pair spinning about its axis
    k.moved = sqrt(squared(slip));
    k.turned = sqrt(squared(dw));
    const FrameOf<T> m = mid_frame<T>(in.t1_old, in.n_old, k.f);
    k.du_x = dot(slip, m.t1);
    k.du_y = dot(slip, m.t2);
    k.dtwist = dot(dw, m.n);
    k.theta = k.theta + V3<T>(dot(dw, m.t1), dot(dw, m.t2), k.dtwist);
  }
  return k;
}
