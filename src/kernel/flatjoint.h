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
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace fj {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

// ---------------------------------------------------------------------------
// Element layout of the interface disc: N_r rings of equal width x N_alpha sectors.
// Stored for a disc of unit radius; scaled by R_b (area R^2, first moment R^3,
// second moment R^4) for each bond.
// ---------------------------------------------------------------------------
struct Element {
  double area;        // element area on the unit disc
  Vec2 first_moment;  // integral of rho dA over the element (= area * centroid)
  Vec2 centroid;      // element centroid in the interface frame
  double ixx, ixy, iyy;  // integral of rho rho^T dA, about the disc centre
};

#ifndef FJ_MAX_ELEMENTS
#define FJ_MAX_ELEMENTS 16  // cmake -DFJ_MAX_ELEMENTS=32 for finer interfaces (more memory)
#endif

class Layout {
public:
  // Elements a bond's history has room for: every contact of the pair style reserves
  // 20 + 2 x kMaxElements doubles, so the cap is a build option, not a run-time one.
  static constexpr int kMaxElements = FJ_MAX_ELEMENTS;
  static_assert(kMaxElements >= 1 && kMaxElements <= 32, "FJ_MAX_ELEMENTS must be in 1..32 (bit masks)");
  static constexpr int kMaxRings = 8;
  static constexpr int kMaxSectors = 32;

  Layout() = default;
  Layout(int n_rings, int n_sectors);  // any counts >= 1 (throws otherwise); a bond's
                                       // history holds at most kMaxElements: see check()

  int rings() const { return n_r_; }
  int sectors() const { return n_alpha_; }
  int size() const { return static_cast<int>(elements_.size()); }
  const Element& operator[](int e) const { return elements_[e]; }

  // Lumped polar moment sum_e A_e |c_e|^2 on the unit disc: the layout's own
  // twisting stiffness factor (M_t = k_s R_b^4 * this * theta_t), -> pi/2 when refined.
  double lumped_polar_moment() const { return polar_; }

  // Sums over all elements on the unit disc (closed-form evaluation of intact bonds).
  double area() const { return area_; }
  const Vec2& first_moment() const { return first_; }
  double ixx() const { return ixx_; }
  double ixy() const { return ixy_; }
  double iyy() const { return iyy_; }
  double max_centroid_radius() const { return cmax_; }

  // "" when (n_rings, n_sectors) fits a bond's history, else a sentence naming the limit.
  static std::string check(int n_rings, int n_sectors);

private:
  int n_r_ = 0, n_alpha_ = 0;
  std::vector<Element> elements_;
  double area_ = 0, ixx_ = 0, ixy_ = 0, iyy_ = 0, polar_ = 0, cmax_ = 0;
  Vec2 first_ = Vec2::Zero();
};

// ---------------------------------------------------------------------------
// Per-bond history layout: one table, in the order the adapter registers it.
// All slots are stored in the canonical (lower tag first) orientation, so none
// flips sign when the pair is seen from the other atom.
// ---------------------------------------------------------------------------
namespace slot {
enum : int {
  kFlag = 0,        // 0 never bonded, 1 bonded (installed)
  kD0 = 1,          // centre distance at installation [m]
  kT1 = 2,          // interface frame first axis t1 (global, 3 slots)
  kNormal = 5,      // normal at the last update (global, 3 slots)
  kTheta = 8,       // relative rotation of body 2 w.r.t. 1 in (t1,t2,n) [rad] (3 slots)
  kMaskTension = 11,  // bit e set: element e failed in tension
  kMaskShear = 12,    // bit e set: element e failed in shear
  kStepFirst = 13,    // time step of the first element failure (-1: none)
  kStepLast = 14,     // time step of the last element failure (-1: none)
  kTensile = 15,      // local tensile strength t of this bond [Pa]
  kCohesion = 16,     // local cohesion c of this bond [Pa]
  kSlip = 17,         // intact bond: accumulated tangential displacement U in (t1,t2) [m] (2 slots)
  kDistPrev = 19,     // centre distance at the last update [m] (with kNormal: x2 - x1 then)
  kShear = 20,        // once an element failed: element shear forces on body 2 in (t1,t2) [N]
                      // (2 per element); while intact they follow from kSlip and the twist
  kSize = kShear + 2 * Layout::kMaxElements  // what the adapter reserves per contact
};
}  // namespace slot

// History doubles a bond with this layout uses (<= slot::kSize when check() passes).
inline int history_size(const Layout& l) { return slot::kShear + 2 * l.size(); }

std::vector<std::string> history_names();  // kSize names, "fj_flag", "fj_d0", ...

// ---------------------------------------------------------------------------
// Parameters of one bond, made once from the type pair and the two radii.
// ---------------------------------------------------------------------------
struct Material {          // per type pair, as the deck gives it
  double emod = 0;         // E*: local Young's modulus [Pa]
  double kratio = 1;       // K* = k_n / k_s [-]
  double tensile = 0;      // t: local tensile strength [Pa]
  double cohesion = 0;     // c: local cohesion [Pa]
  double friction_angle = 0;  // phi: local friction angle [deg]
  double friction = 0;     // mu: residual friction coefficient [-]
  double radius_multiplier = 1;  // lambda [-]
  double gap = 0;          // installation gap g_i [m]
};

std::string check(const Material& m);  // "" if valid, else "keyword value: allowed range"

struct BondParams {
  double kn;       // normal stiffness per area k_n = E*/(R1+R2) [Pa/m]  (Potyondy 2012 "emod" method)
  double ks;       // shear stiffness per area k_s = k_n / K* [Pa/m]
  double rb;       // interface radius R_b = lambda min(R1,R2) [m]
  double tan_phi;  // tan(phi)
  double mu;       // residual friction coefficient
};

BondParams make_params(const Material& m, double r1, double r2);
BondParams make_params(const Material& m, double tan_phi, double r1, double r2);  // tan cached

// ---------------------------------------------------------------------------
// Kinematics of the pair in canonical order (x, v, omega of body 1 and 2).
// ---------------------------------------------------------------------------
// Relative translation is taken from the positions (x2 - x1 now and at the last update), so it
// holds for integrated spheres (half-step velocities) and prescribed ones (fix move) alike;
// rotation from the spins w, as LIGGGHTS keeps no orientation.
struct Pair {
  Vec3 x1, x2, w1, w2;
  double r1, r2;
};

struct Result {
  Vec3 force1 = Vec3::Zero(), torque1 = Vec3::Zero();  // on body 1 (torque about its centre)
  Vec3 force2 = Vec3::Zero(), torque2 = Vec3::Zero();  // on body 2
  Vec3 moment2 = Vec3::Zero();  // moment on body 2 about the interface centre
  double normal_force = 0;      // sum of element normal forces, tension positive [N]
  double gap = 0;               // surface gap of the pair, |x2 - x1| - R1 - R2 [m]
  int new_tension = 0;          // elements that failed in tension in this update
  int new_shear = 0;            // elements that failed in shear in this update
  double released = 0;          // strain energy released by those failures [J]
  double friction = 0;          // energy dissipated by friction in this update [J]
  double stored = 0;            // strain energy in the bond after the update [J] (with_energy)
  double motion = 0;            // relative motion over the step at the interface: centre
                                // displacement + R_b x rotation [m] (0 when not advanced)
};

// True if the surface gap is within the installation gap.
bool within_installation_gap(const Pair& p, double gap);

// Writes a stress-free bond into h (history_size(layout) doubles): frame, strengths, zero forces.
void install(double* h, const Layout& layout, const Pair& p, double tensile, double cohesion);

// One update of a bond over dt. commit=false evaluates the forces of the stored state
// (dt is ignored) without changing h: used for setup passes and output. Result::stored is
// filled only with with_energy (the time-stepping loop does not pay for it).
Result update(double* h, const Pair& p, const BondParams& bp, const Layout& layout,
              double dt, bool commit, long step, bool with_energy = false);

// Fails every still-bonded element in tension (the pair has left the bond range).
Result break_remaining(double* h, const Pair& p, const BondParams& bp, const Layout& layout,
                       long step);

// The pair left the bond range unseen (between runs, or by a jump past the contact distance):
// every still-bonded element fails in tension, the strain energy the bond held at its last
// update is released, and the bond is forgotten (kFlag 0). Needs no positions.
Result retire(double* h, const BondParams& bp, const Layout& layout, long step);

// Counts from the state slots.
int failed_tension(const double* h);
int failed_shear(const double* h);
int bonded_elements(const double* h, const Layout& layout);

// Critical time-step contributions of one bond to one of its spheres (PFC style:
// sum of contact stiffnesses per sphere, Itasca PFC 6 "Timestep Determination").
struct Stiffness {
  double translational;  // k_n A + k_s A  [N/m]
  double rotational;     // k_s A c^2 + max(k_n I, k_s J)  [N m/rad]
};
Stiffness bond_stiffness(const BondParams& bp, double lever);

}  // namespace fj
