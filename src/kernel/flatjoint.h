// Flat-joint bond kernel: plain C++ (Eigen only), no LIGGGHTS types.
//
// After Potyondy's flat-joint model (Potyondy 2012, "A flat-jointed bonded-particle
// material for hard rock", ARMA 12-501; PFC 6 "Flat-Joint Model" documentation) as the
// seed deliverable D3.1 (section 2) uses it. Conventions:
//   * body 1 is the atom with the lower tag, body 2 the higher one; every quantity is
//     computed in that canonical order so that a bond seen by two MPI ranks evolves
//     bit-identically on both;
//   * n points from body 1 to body 2; tension (opening) is positive;
//   * the interface frame (t1, t2, n) turns with the pair; shear forces and the
//     relative rotation are stored in that frame.
//
// The law is split into sub-models (src/kernel/law/): kinematics -> element trial ->
// failure criterion -> post-failure (open joint / Coulomb slide) -> sums; intact bonds take a
// closed-form screen past the element loop. The state is committed once, in advance().
// The bond functions require layout.fits_history() and never throw.
#pragma once

#include <string>

#include "bond_state.h"
#include "layout.h"
#include "pair.h"
#include "properties.h"

namespace fj {

// The parameters keep a pointer to m's softening law (BondParams::soft): m must outlive them, so a
// temporary material is refused at compile time (the deleted overloads).
BondParams make_params(const Material& m, double r1, double r2);
BondParams make_params(const Material& m, double tan_phi, double r1, double r2);  // tan cached
BondParams make_params(const Material&& m, double r1, double r2) = delete;
BondParams make_params(const Material&& m, double tan_phi, double r1, double r2) = delete;
BondParams make_params(const Material&& m, double tan_phi, double r1, double r2, double kn, double ks) = delete;
// ... with the stiffnesses per area k_n, k_s already made (four at once: the overload below)
inline BondParams make_params(const Material& m, double tan_phi, double r1, double r2, double kn, double ks) {
  BondParams b;
  b.kn = kn;
  b.ks = ks;
  b.rb = m.radius_multiplier * (r1 < r2 ? r1 : r2);  // R_b = lambda min(R1, R2)
  b.tan_phi = tan_phi;
  b.mu = m.friction;
  b.soft = softens(m) ? &m : nullptr;
  return b;
}

// True if the surface gap is within the installation gap.
bool within_installation_gap(const Pair& p, double gap);

// Writes a stress-free bond: frame, strengths, zero forces (history_size(layout) doubles).
void install(BondView b, const Layout& layout, const Pair& p, double tensile, double cohesion);

enum class Energy { kSkip, kCompute };  // whether Result::stored is filled (costs a few flops)

// One step of the bond over dt: forces, failures, friction; the new state committed to b.
Result advance(BondView b, const Pair& p, const BondParams& bp, const Layout& layout, double dt, long step,
               Energy energy = Energy::kSkip);

// Up to kBatch intact bonds advanced side by side, each exactly as advance(b[l], p[l], bp[l],
// layout, dt, step) would (to the last bit, with Energy::kSkip): returns the mask of the lanes
// done (bit l: state committed, r[l] filled). A lane left out (not intact, an element may fail
// in this step, a turn of 1e-3 rad or more per step) is untouched: advance() it.
constexpr int kBatch = 4;
unsigned advance_intact(const BondView* b, const Pair* p, const BondParams* bp, int n, const Layout& layout,
                        double dt, Result* r);

// The lanes the batch runs on: "avx2" where the processor has it, else "sse2" (x86-64) or
// "scalar"; use_batch_lanes picks one of those available (tests), false for any other.
const char* batch_lanes();
bool use_batch_lanes(const std::string& name);

// make_params(*m[l], tan_phi[l], r1[l], r2[l]) for n <= kBatch lanes side by side (bit for bit).
void make_params(const Material* const* m, const double* tan_phi, const double* r1, const double* r2, int n,
                 BondParams* out);

// The forces and stored energy of the stored state at the pair's current positions, changing
// nothing (setup passes, computes, output).
Result evaluate(ConstBondView b, const Pair& p, const BondParams& bp, const Layout& layout);

// Fails every still-bonded element in tension (the pair has left the bond range).
Result break_remaining(BondView b, const Pair& p, const BondParams& bp, const Layout& layout, long step);

// The pair left the bond range unseen (between runs, or by a jump past the contact distance):
// every still-bonded element fails in tension, the strain energy the bond held at its last
// update is released, and the bond is forgotten (kFlag 0). `now` gives the pair's radii and thermal
// strains in canonical order (its positions are not used): a heated bond's rest length depends on
// them (law/thermal.h).
Result retire(BondView b, const Pair& now, const BondParams& bp, const Layout& layout, long step);

// Critical time-step contributions of one bond to one of its spheres (PFC style:
// sum of contact stiffnesses per sphere, Itasca PFC 6 "Timestep Determination").
struct Stiffness {
  double translational;  // k_n A + k_s A  [N/m]
  double rotational;     // k_s A c^2 + max(k_n I, k_s J)  [N m/rad]
};
Stiffness bond_stiffness(const BondParams& bp, double lever);

}  // namespace fj
