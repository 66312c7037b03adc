// Post-processing formulas (no LIGGGHTS types), derived in docs/formulas.md.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace fj::post {

struct LineFit {
  double slope = 0, intercept = 0, r2 = 0;
  int points = 0;
};
// Least-squares line through (x[i], y[i]) for the indices in idx.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<size_t>& idx);

// ---- uniaxial tension
struct TensionWindow {
  double lo = 0.1, hi = 0.5;  // E_ap: points before the peak with stress in [lo, hi] x peak
};
struct TensionResult {
  LineFit fit;                 // E_ap = fit.slope
  double peak_stress = 0, peak_strain = 0;
  size_t peak_index = 0;
  double secant = 0;           // E_s = peak stress / strain at the peak (seed section 4.2.1)
  double ratio = 0;            // E_s / E_ap
  double softening = 0;        // post-peak: (stress at the last point - peak) / (strain there - peak strain)
  double final_stress = 0;
};
TensionResult analyse_tension(const std::vector<double>& strain, const std::vector<double>& stress,
                              TensionWindow w = {});

// ---- cyclic tension: phase +1 loading, -1 unloading; cycles numbered from 1
struct CycleResult {
  int cycle = 0;
  double peak_stress = 0, reversal_strain = 0;
  LineFit unloading;           // E = unloading.slope over [lo, hi] x the reversal stress
  double damage = 0;           // D = 1 - E / E_ap (docs/formulas.md)
  double residual_strain = 0;  // strain at zero stress: last unloading point - its stress / E
};
struct CyclicResult {
  LineFit first_loading;       // E_ap over [0.2, 0.9] x the first reversal stress
  std::vector<CycleResult> cycles;
};
CyclicResult analyse_cyclic(const std::vector<double>& strain, const std::vector<double>& stress,
                            const std::vector<double>& cycle, const std::vector<double>& phase);

// ---- wedge splitting test (Tschegg; Harmuth for refractories)
struct WstGeometry {
  double wedge_angle_deg = 10;  // alpha
  double wedge_friction = 0;    // mu at the wedge faces
  double ligament_width = 0;    // b [m]
  double ligament_height = 0;   // h [m]
  double lever = 0;             // y: lever of F_H to the ligament centroid [m]
  double youngs_modulus = 0;    // E for l_ch and B [Pa]
  double cutoff = 0.15;         // G_f integrates up to F_H falling to cutoff x F_max after the peak
};
// The geometry lines a WST deck writes into its series ("# @ligament_width 0.012", examples/wst/
// in.wst), the field each sets and the fjpost option that overrides it; youngs_modulus is optional
// (only l_ch and B use it).
struct WstMetaKey {
  const char* key;
  double WstGeometry::*field;
  const char* option;
};
inline constexpr std::array<WstMetaKey, 6> kWstMetaKeys = {{{"ligament_width", &WstGeometry::ligament_width, "--ligament-width"},
                                                            {"ligament_height", &WstGeometry::ligament_height, "--ligament-height"},
                                                            {"lever", &WstGeometry::lever, "--lever"},
                                                            {"youngs_modulus", &WstGeometry::youngs_modulus, "--E"},
                                                            {"wedge_angle_deg", &WstGeometry::wedge_angle_deg, "--wedge-angle"},
                                                            {"wedge_friction", &WstGeometry::wedge_friction, "--wedge-friction"}}};
// F_H from F_V at a wedge of angle alpha with friction mu on its faces:
// F_H = F_V (1 - mu tan(alpha/2)) / (2 (tan(alpha/2) + mu)); mu = 0: F_V / (2 tan(alpha/2)).
double splitting_force(double fv, double alpha_deg, double mu);
struct WstResult {
  double fh_max = 0, opening_at_max = 0;
  double work = 0;              // integral of F_H d(delta) up to the cut-off [J]
  double cutoff_opening = 0;    // where the integral stopped
  bool reached_cutoff = false;  // false: the curve ended above the cut-off (G_f is a lower bound)
  double gf = 0;                // G_f = work / (b h) [J/m^2]
  double sigma_nt = 0;          // F_H,max / (b h) (1 + 6 y / h) [Pa]
  double lch = 0;               // G_f E / sigma_NT^2 [m]
  double brittleness = 0;       // B = sigma_NT^2 h / (G_f E)
};
WstResult analyse_wst(const std::vector<double>& opening, const std::vector<double>& fh, const WstGeometry& g);

// ---- cracks from a bond table (compute flatjoint/local): spread of the failed bonds about a plane
struct CrackResult {
  long bonds = 0, damaged = 0, broken = 0;      // state 1 and state 2
  long tension_elements = 0, shear_elements = 0;
  double plane = 0;        // position of the crack plane along the axis (given, or the median)
  double spread = 0;       // RMS distance of damaged and broken bonds from the plane [m]
  double spread_over_size = 0;  // spread / mean interface radius: ~1 a straight crack, larger deviated
  double spread_broken = 0;     // the same over the fully broken bonds only (the macro-crack) [m]
};
struct BondRow {
  double x[3];
  int state, tension, shear;  // 0 intact, 1 partly damaged, 2 broken; elements separated in tension, shear
  double radius;
  int softening = 0;          // elements softening (partly open; flatjointFractureEnergy), 0 in older dumps
  double damage = 0;          // the elements' area-weighted damage (softening D, separated 1)
};
CrackResult analyse_cracks(const std::vector<BondRow>& bonds, int axis, const double* plane);

// ---- periodic homogenisation probes: rows of relaxed (strain, stress) states in Voigt order
// xx yy zz yz xz xy (engineering shear strains); the stiffness columns of the probed strain
// components by least squares, sigma = C epsilon.
struct ProbeResult {
  int probes = 0;
  std::array<bool, 6> probed{};       // strain components excited by some probe
  std::array<std::array<double, 6>, 6> stiffness{};  // C [Pa]; NaN in columns not probed
  bool full = false;                  // all six probed: full anisotropic analysis
  double youngs[3] = {0, 0, 0};       // E_x, E_y, E_z from the normal block's compliance
  double poisson[3][3] = {};          // nu_ij = -S_ij / S_ii (normal block)
  double e_mean = 0, nu_mean = 0;     // averages of E_i and of the six nu_ij
  double e_spread = 0;                // (max - min) / mean of E_i: directional anisotropy
  double nu_spread = 0;               // max - min of the six nu_ij
  double shear_coupling = 0;          // max |C_shear,normal| / mean C_ii: 0 for orthotropic symmetry
  double bulk_hill = 0, shear_hill = 0, e_hill = 0, nu_hill = 0;  // Voigt-Reuss-Hill (full only)
  double anisotropy_au = 0;           // universal anisotropy index A^U (full only; 0 isotropic)
};
ProbeResult analyse_probes(const std::vector<std::array<double, 6>>& strain, const std::vector<std::array<double, 6>>& stress);

// ---- dilatometry: thermal strain against temperature over heating and cooling branches
// (a temperature program of fix flatjoint/temperature; docs/formulas.md "Dilatometry")
struct ThermalBranch {
  bool heating = true;
  size_t first = 0, last = 0;  // rows of the branch (inclusive)
  double t_from = 0, t_to = 0;
  LineFit fit;                 // mean expansion coefficient alpha = d strain / dT over the branch
};
struct DilatometryResult {
  std::vector<ThermalBranch> branches;   // monotonic runs of the temperature (holds skipped)
  std::vector<double> alpha;             // alpha(T) per row: slope of strain over +-window K about it
  double loop_area = 0;                  // |closed integral of strain dT| over the rows [K]
  double residual_strain = 0;            // strain at the last row - at the first
  double t_min = 0, t_max = 0;
};
DilatometryResult analyse_dilatometry(const std::vector<double>& temperature, const std::vector<double>& strain,
                                      double window);

}  // namespace fj::post
