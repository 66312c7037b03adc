// The element laws of the flat joint on any number type (law/number.inl): stiffness per area and
// the truncated Mohr-Coulomb envelope. No include guard: included inside a namespace by
// law/element.h, and again inside the avx2 region of flatjoint_batch.cpp.

// Normal stiffness per area k_n = E*/L with L = R1 + R2 (Potyondy 2012, "emod" method).
template <class T>
FJ_LAW_INLINE T normal_stiffness(const T& emod, const T& r1, const T& r2) {
  return emod / (r1 + r2);
}
// Shear stiffness per area k_s = k_n / K*.
template <class T>
FJ_LAW_INLINE T shear_stiffness(const T& kn, const T& kratio) {
  return kn / kratio;
}

// The Mohr-Coulomb line of the truncated envelope (seed D3.1 Fig. 2, tension positive): the shear
// strength tau_c = c - sigma tan(phi) at normal stress sigma.
template <class T>
FJ_LAW_INLINE T shear_strength(const T& sigma, const T& cohesion, const T& tan_phi) {
  return cohesion - sigma * tan_phi;
}

// A stress point strictly inside the envelope: below the tension cut-off t and the Mohr-Coulomb
// line (double: a truth value; lanes: a mask).
template <class T>
FJ_LAW_INLINE auto inside_envelope(const T& sigma, const T& tau, const T& tensile, const T& cohesion, const T& tan_phi) {
  return (sigma < tensile) & (tau < shear_strength(sigma, cohesion, tan_phi));
}
