// fjpost's reports of mechanical tests: tension, cyclic tension, the wedge splitting test and the
// periodic homogenisation probes (reports.h; formulas in analysis.h, docs/formulas.md).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bounds.h"
#include "reports_detail.h"

namespace fj::post {
namespace {

// Voigt, Reuss and HS bounds beside a probe result when the series names the two phases
// (`# @phase1_E`, `@phase1_nu`, `@phase2_E`, `@phase2_nu`, `@fraction` of phase 2; phase 2 with
// E = 0 is a pore), and where E and nu lie between the HS bounds (0 on HS-, 1 on HS+).
void add_bounds(const Series& s, double E, double nu, Report& r) {
  const auto meta = [&](const char* k) { const auto it = s.meta.find(k); return it == s.meta.end() ? 0.0 : it->second; };
  const double e1 = meta("phase1_E"), e2 = meta("phase2_E"), f = meta("fraction");
  if (!(e1 > 0)) return;
  const Moduli m1 = from_youngs_poisson(e1, meta("phase1_nu"));
  const Moduli m2 = e2 > 0 ? from_youngs_poisson(e2, meta("phase2_nu")) : Moduli{0, 0};
  const Bounds b = composite_bounds(m1, m2, f);
  const double el = youngs(b.hs_lower), eu = youngs(b.hs_upper);
  const double nl = poisson(b.hs_lower), nu_u = poisson(b.hs_upper);
  r.add("fraction", f);
  r.add("E_HS_lower_Pa", el);
  r.add("E_HS_upper_Pa", eu);
  r.add("E_voigt_Pa", youngs(b.voigt));
  r.add("E_reuss_Pa", youngs(b.reuss));
  r.add("E_HS_position", eu > el ? (E - el) / (eu - el) : std::nan(""));
  r.add("nu_HS_lower", nl);
  r.add("nu_HS_upper", nu_u);
  r.add("nu_HS_position", nu_u != nl ? (nu - nl) / (nu_u - nl) : std::nan(""));
  const double tol = 1e-9 * std::max(std::abs(eu), 1.0);
  if (E < el - tol || E > eu + tol) r.notes.push_back("E lies outside the HS bounds");
}


// The energy the bonds dissipated (compute flatjoint 9 fracture + 10 friction: the series' columns
// bond_fracture_energy, bond_friction_energy) at the G_f cut-off, against G_f b h, the load's work
// there: what of it the cracks took, the rest still stored, damped or in the load train.
void add_bond_energy(const Series& s, const std::vector<double>& d, const WstResult& w, const WstGeometry& g,
                     Report& r) {
  if (!s.has("bond_fracture_energy")) return;
  const auto& fr = s.column("bond_fracture_energy");
  const std::vector<double> none(fr.size(), 0.0);
  const auto& fc = s.has("bond_friction_energy") ? s.column("bond_friction_energy") : none;
  size_t k = 0;  // the last row within the cut-off opening
  for (size_t i = 0; i < d.size(); ++i)
    if (d[i] <= w.cutoff_opening) k = i;
  const double area = g.ligament_width * g.ligament_height, work = w.gf * area;
  r.add("bond_fracture_energy_at_cutoff_J", fr[k]);
  r.add("bond_friction_energy_at_cutoff_J", fc[k]);
  r.add("G_f_times_ligament_area_J", work);
  if (work > 0) r.add("bond_dissipation_over_G_f_area", (fr[k] + fc[k]) / work);
  r.add("bond_fracture_energy_at_end_J", fr.back());
  r.notes.push_back("bond dissipation: fracture + friction in the bonds at the cut-off, against G_f b h (the load's work there)");
}


}  // namespace

Report tension(const Series& s, PostOptions& o, Outputs& out) {
  Report r{s.path, "tension", {}, {}};
  const auto& e = strain_column(s, o);
  const auto& sg = s.column("stress_Pa");
  const TensionResult t = analyse_tension(e, sg, {o.lo, o.hi});
  o.tension_e = t.fit.slope;
  r.add("E_ap_Pa", t.fit.slope);
  r.add("E_ap_fit_R2", t.fit.r2);
  r.count("E_ap_fit_points", static_cast<long>(t.fit.points));
  r.add("strength_Pa", t.peak_stress);
  r.add("peak_strain", t.peak_strain);
  r.add("E_s_Pa", t.secant);
  r.add("E_s_over_E_ap", t.ratio);
  r.add("post_peak_slope_Pa", t.softening);
  r.add("final_stress_Pa", t.final_stress);
  r.notes.push_back("E_ap: least-squares line of stress against " + o.strain + " strain before the peak, stress in [" +
                    num(o.lo) + ", " + num(o.hi) + "] x peak; E_s = peak / strain at the peak");
  if (s.has("grip_imbalance")) {
    const auto& q = s.column("grip_imbalance");
    double m = 0;
    for (size_t i = 0; i <= t.peak_index; ++i) m += q[i];
    m /= t.peak_index + 1;
    r.add("grip_imbalance_before_peak", m);
    if (m > 0.05) r.notes.push_back("warning: mean grip-force imbalance " + num(m) + " > 0.05: loading too fast to be quasi-static");
  }
  out.text("stress_strain.csv", csv({o.strain + "_strain", "stress_Pa"}, {&e, &sg}));
  if (!o.no_png) {
    std::vector<double> mpa(sg.size());
    for (size_t i = 0; i < sg.size(); ++i) mpa[i] = sg[i] * 1e-6;
    Curve c{e, mpa, "", false, false};
    Curve fit{{0, t.peak_strain}, {t.fit.intercept * 1e-6, (t.fit.intercept + t.fit.slope * t.peak_strain) * 1e-6},
              "E_ap " + num(t.fit.slope * 1e-9) + " GPa", false, false, false};
    // the secant E_s from the origin to the peak: E_s / E_ap is the seed's non-linearity measure
    Curve secant{{0, t.peak_strain}, {0, t.peak_stress * 1e-6}, "E_s " + num(t.secant * 1e-9) + " GPa", false, false, false};
    out.png("stress_strain.png", {c, fit, secant}, o.strain + " strain", "stress [MPa]", "uniaxial tension");
  }
  return r;
}

Report cyclic(const Series& s, const PostOptions& o, Outputs& out) {
  Report r{s.path, "cyclic", {}, {}};
  const auto& e = strain_column(s, o);
  const auto& sg = s.column("stress_Pa");
  const CyclicResult c = analyse_cyclic(e, sg, s.column("cycle"), s.column("phase"));
  r.add("E_ap_Pa", c.first_loading.slope);
  r.add("E_ap_fit_R2", c.first_loading.r2);
  std::vector<double> k, pk, rev, eu, d, res;
  for (const CycleResult& cr : c.cycles) {
    const std::string p = "cycle" + std::to_string(cr.cycle) + "_";
    r.add(p + "peak_stress_Pa", cr.peak_stress);
    r.add(p + "reversal_strain", cr.reversal_strain);
    r.add(p + "unloading_modulus_Pa", cr.unloading.slope);
    r.add(p + "damage", cr.damage);
    r.add(p + "residual_strain", cr.residual_strain);
    k.push_back(cr.cycle), pk.push_back(cr.peak_stress), rev.push_back(cr.reversal_strain), eu.push_back(cr.unloading.slope);
    d.push_back(cr.damage);
    res.push_back(cr.residual_strain);
  }
  r.notes.push_back("E_ap: first loading, stress in [0.2, 0.9] x its reversal stress; E per cycle: unloading in [0.2, 0.8] x its reversal stress; D = 1 - E / E_ap; residual strain = last unloading point - its stress / E");
  out.text("stress_strain.csv", csv({o.strain + "_strain", "stress_Pa"}, {&e, &sg}));
  out.text("cycles.csv", csv({"cycle", "peak_stress_Pa", "reversal_strain", "unloading_modulus_Pa", "damage", "residual_strain"},
                             {&k, &pk, &rev, &eu, &d, &res}));
  if (!o.no_png) {
    std::vector<double> mpa(sg.size());
    for (size_t i = 0; i < sg.size(); ++i) mpa[i] = sg[i] * 1e-6;
    out.png("stress_strain.png", {{e, mpa, "", false, false}}, o.strain + " strain", "stress [MPa]", "cyclic tension");
    out.png("damage.png", {{k, d, "", false, false}}, "cycle", "damage 1 - E / E_ap", "damage per cycle");
  }
  return r;
}

Report wst(const Series& s, const PostOptions& o, Outputs& out) {
  Report r{s.path, "wst", {}, {}};
  WstGeometry g = o.wst;
  for (const WstMetaKey& k : kWstMetaKeys)  // the deck's geometry; an option given on the command line wins
    if (!o.given.count(k.option) && s.meta.count(k.key)) g.*k.field = s.meta.at(k.key);
  if (g.youngs_modulus == 0 && o.tension_e > 0) {  // E_ap of a tension series given in the same run
    g.youngs_modulus = o.tension_e;
    r.notes.push_back("E for l_ch and B: E_ap " + num(o.tension_e) + " Pa of the tension series of this run");
  }
  const auto& d = s.column("opening");
  std::vector<double> fh;
  if (s.has("fh")) fh = s.column("fh");
  else for (double fv : s.column("fv")) fh.push_back(splitting_force(fv, g.wedge_angle_deg, g.wedge_friction));
  const WstResult w = analyse_wst(d, fh, g);
  r.add("F_H_max_N", w.fh_max);
  // quasi-static indicators up to the peak, over the points above 10 % of it (the start-up excluded)
  size_t ipk = 0;
  for (size_t i = 0; i < fh.size(); ++i) if (fh[i] > fh[ipk]) ipk = i;
  for (const char* col : {"imbalance", "ke_over_strain_energy"}) {
    if (!s.has(col)) continue;
    const auto& q = s.column(col);
    double sum = 0, top = 0;
    int n = 0;
    for (size_t i = 0; i <= ipk; ++i)
      if (fh[i] > 0.1 * w.fh_max) sum += q[i], top = std::max(top, q[i]), ++n;
    if (std::string(col) == "imbalance") {
      r.add("left_right_imbalance", n ? sum / n : 0);
      if (n && sum / n > 0.05) r.notes.push_back("warning: mean left/right imbalance above 0.05: not quasi-static or not symmetric");
    } else {
      r.add("ke_over_strain_max_to_peak", top);
    }
  }
  r.add("opening_at_F_H_max_m", w.opening_at_max);
  r.add("G_f_J_per_m2", w.gf);
  r.add("cutoff_opening_m", w.cutoff_opening);
  r.add("sigma_NT_Pa", w.sigma_nt);
  if (g.youngs_modulus > 0) r.add("l_ch_m", w.lch), r.add("brittleness_B", w.brittleness);
  else r.notes.push_back("no Young's modulus (--E or '# @youngs_modulus'): l_ch and B not computed");
  r.notes.push_back("G_f integrates F_H d(opening) up to F_H = " + num(g.cutoff) + " F_max after the peak" +
                    (w.reached_cutoff ? "" : " (not reached: G_f is a lower bound)"));
  add_bond_energy(s, d, w, g, r);
  out.text("fh_opening.csv", csv({"opening_m", "F_H_N"}, {&d, &fh}));
  if (!o.no_png) {
    Curve area{{}, {}, "G_f area", true, false, false};  // openings in um (one unit across the plots)
    for (size_t i = 0; i < d.size() && d[i] <= w.cutoff_opening; ++i) area.x.push_back(d[i] * 1e6), area.y.push_back(fh[i]);
    std::vector<double> um(d.size());
    for (size_t i = 0; i < d.size(); ++i) um[i] = d[i] * 1e6;
    std::vector<Curve> cs;
    if (area.x.size() > 1) cs.push_back(area);
    cs.push_back({um, fh, "F_H", false, false});
    out.png("fh_opening.png", cs, "load-line opening [um]", "F_H [N]", "wedge splitting test");
  }
  return r;
}

// Periodic homogenisation probes (kind "probe"): one row per relaxed probe, strains e_xx .. e_xy
// (engineering shear) and stresses s_xx .. s_xy [Pa] in Voigt order.
Report probe(const Series& s, Outputs& out) {
  Report r{s.path, "probe", {}, {}};
  static const char* comp[6] = {"xx", "yy", "zz", "yz", "xz", "xy"};
  const ProbeRows rows = probe_rows(s);
  const ProbeResult p = analyse_probes(rows.strain, rows.stress);
  r.count("probes", p.probes);
  if (s.has("relaxed")) {
    int unrelaxed = 0;
    for (double v : s.column("relaxed")) unrelaxed += v != 1;
    if (unrelaxed) r.notes.push_back("warning: " + std::to_string(unrelaxed) + " probe(s) did not relax (column relaxed 0): raise maxchunks");
  }
  for (int i = 0; i < 3; ++i) r.add(std::string("E_") + "xyz"[i] + "_Pa", p.youngs[i]);
  r.add("E_mean_Pa", p.e_mean);
  r.add("nu_mean", p.nu_mean);
  r.add("E_directional_spread", p.e_spread);
  r.add("nu_spread", p.nu_spread);
  r.add("normal_shear_coupling", p.shear_coupling);
  if (p.full) {
    r.add("E_hill_Pa", p.e_hill);
    r.add("nu_hill", p.nu_hill);
    r.add("anisotropy_AU", p.anisotropy_au);
  } else {
    r.notes.push_back("shear probes missing: only the probed columns of C; E_i and nu_ij from the normal block");
  }
  add_bounds(s, p.full ? p.e_hill : p.e_mean, p.full ? p.nu_hill : p.nu_mean, r);
  std::ostringstream c;
  c << "row,C_1,C_2,C_3,C_4,C_5,C_6\n";
  for (int i = 0; i < 6; ++i) {
    c << comp[i];
    for (int j = 0; j < 6; ++j) c << "," << (std::isnan(p.stiffness[i][j]) ? "" : num(p.stiffness[i][j]));
    c << "\n";
  }
  out.text("stiffness.csv", c.str());
  return r;
}
}  // namespace fj::post
