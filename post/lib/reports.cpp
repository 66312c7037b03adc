#include "reports.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "bond_columns.h"
#include "bounds.h"
#include "weibull_fit.h"

namespace fs = std::filesystem;

namespace fj::post {
namespace {

const auto num = report_number;

const std::vector<double>& strain_column(const Series& s, const PostOptions& o) {
  return s.column(o.strain == "grip" ? "grip_strain" : "gauge_strain");
}

// Points with integer and double arrays as VTK XML PolyData, written whole or not at all.
void write_vtp(Outputs& out, const std::string& name, vtkPoints* pts, std::initializer_list<vtkIntArray*> ints,
               std::initializer_list<vtkDoubleArray*> doubles) {
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> verts;  // one vertex cell per point: ParaView's default view shows them
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i) verts->InsertNextCell(1, &i);
  pd->SetVerts(verts);
  for (auto* a : ints) pd->GetPointData()->AddArray(a);
  for (auto* a : doubles) pd->GetPointData()->AddArray(a);
  out.polydata(name, pd);
}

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

// A bond dump X.dump with its series X_series.txt beside it (the WST deck writes wst.dump and
// wst_series.txt): `fjpost wst.dump` analyses both, the series first.
void add_companion_series(std::vector<std::string>& inputs, const std::function<void(const std::string&)>& say) {
  const std::vector<std::string> given = inputs;
  for (const auto& in : given) {
    const fs::path p(in);
    if (p.extension() != ".dump") continue;
    const fs::path series = p.parent_path() / (p.stem().string() + "_series.txt");
    bool listed = false;
    for (const auto& g : inputs) listed = listed || (fs::exists(g) && fs::exists(series) && fs::equivalent(g, series));
    if (!listed && fs::is_regular_file(series)) {
      inputs.insert(inputs.begin(), series.string());
      say(in + ": with its series " + series.string());
    }
  }
}

// The groove and notch of a WST series (`# @notch_tip_x` = the centre, `@notch_tip_y`,
// `@notch_width`, `@groove_width`, `@groove_bottom_y`, `@top_y`) for the crack map of a bond dump
// of the same run, unless --wst-outline gave them.
void take_wst_outline(const Series& s, PostOptions& o) {
  if (o.given.count("--wst-outline")) return;
  for (const char* k : {"notch_tip_x", "notch_tip_y", "notch_width", "groove_width", "groove_bottom_y", "top_y"})
    if (!s.meta.count(k)) return;
  WstOutline& w = o.outline;
  w.set = true;
  w.centre = s.meta.at("notch_tip_x"), w.notch_tip = s.meta.at("notch_tip_y"), w.notch_width = s.meta.at("notch_width");
  w.groove_width = s.meta.at("groove_width"), w.groove_bottom = s.meta.at("groove_bottom_y"), w.top = s.meta.at("top_y");
}

// The crack map of the failed bonds (crack_map.h): counts by state and mode in the report, the
// PNG and, per drawn bond, its map position and pixel (crack_map.csv).
void add_crack_map(const std::vector<BondRow>& rows, const PostOptions& o, Report& r, Outputs& out) {
  const int normal = o.map_normal == "auto" ? thinnest_axis(rows) : o.map_normal[0] - 'x';
  const CrackMap map = crack_map(rows, normal);
  r.count("map_normal_axis", normal);
  for (int broken : {1, 0})
    for (int m = 0; m < 3; ++m)
      r.count(std::string("map_") + (broken ? "broken_" : "damaged_") + mode_name(static_cast<FailureMode>(m)),
              map.count[broken][m]);
  r.count("map_softening", map.softening);
  r.notes.push_back(std::string("crack map: damaged bonds projected along ") + "xyz"[normal] +
                    (o.map_normal == "auto" ? " (the thinnest axis of the bonds' extent)" : " (--map-normal)") +
                    (o.outline.set ? "; WST groove and notch outlined" : ""));
  std::vector<double> u, v, col, row, mode, state;
  for (const MapPoint& p : map.points)
    u.push_back(p.u), v.push_back(p.v), col.push_back(p.column), row.push_back(p.row),
        mode.push_back(p.softening ? 3 : static_cast<int>(p.mode)), state.push_back(p.broken ? 2 : 1);
  out.text("crack_map.csv", csv({"u_m", "v_m", "pixel_column", "pixel_row", "mode_tension0_shear1_mixed2_softening3", "state"},
                                {&u, &v, &col, &row, &mode, &state}));
  const std::string png = out.path("crack_map.png");
  crack_map_png(png, map, o.outline, "crack map: " + std::to_string(map.points.size()) + " damaged bonds projected along " + "xyz"[normal]);
  out.written.push_back(png);
}

// The drawn tensile strengths against the Weibull law (seed Fig. 11 top): the law given by
// --weibull-m / --weibull-sigma0, else the maximum-likelihood one; the KS distance beside its 5 %
// critical value; strength_histogram.csv and strengths.png.
void add_strength_histogram(const std::vector<double>& strength, const PostOptions& o, Report& r, Outputs& out) {
  const auto [lo, hi] = std::minmax_element(strength.begin(), strength.end());
  if (strength.size() < 2 || *hi - *lo <= 1e-12 * std::abs(*hi)) {
    r.notes.push_back("strengths: one value for every bond (uniform strength): no Weibull histogram");
    return;
  }
  const bool given = o.weibull_m > 0;
  const WeibullLaw fit = fit_weibull(strength);
  const WeibullLaw law = given ? WeibullLaw{o.weibull_m, o.weibull_sigma0} : fit;
  const double d = ks_distance(strength, law);
  r.count("strengths", static_cast<long>(strength.size()));
  r.add("weibull_m_fit", fit.m);
  r.add("weibull_sigma0_fit_Pa", fit.sigma0);
  r.add("ks_distance", d);
  r.add("ks_critical_5pct", ks_critical(strength.size(), 0.05));
  r.add("ks_critical_1pct", ks_critical(strength.size(), 0.01));
  r.add("ks_p_value", ks_p_value(strength.size(), d));
  r.notes.push_back(std::string("strengths: Kolmogorov-Smirnov distance from the ") +
                    (given ? "given law (m " + num(law.m) + ", sigma0 " + num(law.sigma0) + " Pa)"
                           : "maximum-likelihood law (the critical value is that of a known law: conservative for a fitted one)") +
                    "; critical values c / (sqrt(n) + 0.12 + 0.11 / sqrt(n)), c = 1.3581 at 5 %, 1.6276 at 1 %; p from Kolmogorov's Q");
  const Histogram h = density_histogram(strength, o.bins);
  std::vector<double> cnt(h.count.begin(), h.count.end()), law_density;
  for (double x : h.centre) law_density.push_back(law.density(x));
  out.text("strength_histogram.csv", csv({"bin_low_Pa", "bin_high_Pa", "count", "density_per_Pa", "law_density_per_Pa"},
                                         {&h.low, &h.high, &cnt, &h.density, &law_density}));
  if (o.no_png) return;
  std::vector<double> lo_mpa, hi_mpa, dens_mpa;  // MPa and 1/MPa (one unit for stress across the plots)
  for (size_t b = 0; b < h.low.size(); ++b)
    lo_mpa.push_back(h.low[b] * 1e-6), hi_mpa.push_back(h.high[b] * 1e-6), dens_mpa.push_back(h.density[b] * 1e6);
  Curve curve{{}, {}, std::string(given ? "law" : "fitted law") + ": m " + num(law.m) + ", sigma0 " + num(law.sigma0 * 1e-6) + " MPa",
              false, false, false};
  for (int k = 0; k <= 200; ++k) {
    const double x = h.low.front() + (h.high.back() - h.low.front()) * k / 200.0;
    curve.x.push_back(x * 1e-6), curve.y.push_back(law.density(x) * 1e6);
  }
  const std::string png = out.path("strengths.png");
  plot_histogram_png(png, lo_mpa, hi_mpa, dens_mpa, {curve}, "bond tensile strength t [MPa]",
                     "probability density [1/MPa]", "drawn strengths (" + std::to_string(strength.size()) + " bonds), KS distance " + num(d));
  out.written.push_back(png);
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

Report wst(const Series& s, const PostOptions& o, Outputs& out) {
  Report r{s.path, "wst", {}, {}};
  WstGeometry g = o.wst;
  auto meta = [&](const char* key, const char* option, double& v) {  // an option given on the command line wins
    if (!o.given.count(option) && s.meta.count(key)) v = s.meta.at(key);
  };
  meta("ligament_width", "--ligament-width", g.ligament_width);
  meta("ligament_height", "--ligament-height", g.ligament_height);
  meta("lever", "--lever", g.lever);
  meta("youngs_modulus", "--E", g.youngs_modulus);
  if (g.youngs_modulus == 0 && o.tension_e > 0) {  // E_ap of a tension series given in the same run
    g.youngs_modulus = o.tension_e;
    r.notes.push_back("E for l_ch and B: E_ap " + num(o.tension_e) + " Pa of the tension series of this run");
  }
  meta("wedge_angle_deg", "--wedge-angle", g.wedge_angle_deg);
  meta("wedge_friction", "--wedge-friction", g.wedge_friction);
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

// Dilatometry (kind "thermal"): temperature [K] and thermal strain per row, from a temperature
// program (fix flatjoint/temperature); optional column failed_elements (damage against T).
Report thermal(const Series& s, const PostOptions& o, Outputs& out) {
  Report r{s.path, "thermal", {}, {}};
  const auto& t = s.column("temperature");
  const auto& e = s.column("strain");
  const DilatometryResult d = analyse_dilatometry(t, e, o.alpha_window);
  r.add("T_min_K", d.t_min);
  r.add("T_max_K", d.t_max);
  int k = 0;
  for (const ThermalBranch& b : d.branches) {
    const std::string p = "branch" + std::to_string(++k) + (b.heating ? "_heating_" : "_cooling_");
    r.add(p + "from_K", b.t_from);
    r.add(p + "to_K", b.t_to);
    r.add(p + "alpha_per_K", b.fit.slope);
  }
  const bool cycle = d.branches.size() >= 2;  // a loop needs a heating and a cooling branch
  if (cycle) r.add("loop_area_K", d.loop_area);
  r.add("residual_strain", d.residual_strain);
  r.notes.push_back("alpha per branch: least-squares slope of strain against T over the branch; alpha(T): over +-" +
                    num(o.alpha_window) + " K of each row (--alpha-window); loop area: |closed integral of strain dT|");
  std::vector<const std::vector<double>*> cols = {&t, &e, &d.alpha};
  std::vector<std::string> names = {"temperature_K", "strain", "alpha_per_K"};
  const bool damage = s.has("failed_elements");
  if (damage) {
    cols.push_back(&s.column("failed_elements"));
    names.push_back("failed_elements");
  }
  out.text("dilatometry.csv", csv(names, cols));
  if (!o.no_png) {
    out.png("strain_T.png", {{t, e, "", false, false}}, "temperature [K]", "thermal strain", "dilatometry");
    std::vector<double> ta, a;  // rows where alpha(T) is defined, in 1e-6/K
    for (size_t i = 0; i < t.size(); ++i)
      if (std::isfinite(d.alpha[i])) ta.push_back(t[i]), a.push_back(d.alpha[i] * 1e6);
    out.png("alpha_T.png", {{ta, a, "", false, false}}, "temperature [K]", "alpha [1e-6/K]", "expansion coefficient");
    if (damage)
      out.png("damage_T.png", {{t, s.column("failed_elements"), "", false, false}}, "temperature [K]",
              "failed elements", "damage against temperature");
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

Report bonds(const std::string& path, const PostOptions& o, Outputs& out) {
  Report r{path, "bonds", {}, {}};
  std::vector<std::string> warnings;
  const Snapshot last = pick_snapshot(path, -1, warnings);
  for (const auto& w : warnings) r.notes.push_back("warning: " + w);
  if (!last.local) throw ParseError(path + ": a dump of atoms, not of bonds (dump local of compute flatjoint/local)");
  namespace bc = columns;
  const auto name = [&](int column) { return bc::dump_name(o.compute_id, column); };
  auto col = [&](int column) {
    const int i = last.index(name(column));
    if (i < 0) throw ParseError(path + ":" + std::to_string(last.first_line) + ": missing column " + name(column));
    return i;
  };
  const int cx = col(bc::kCentreX), cy = col(bc::kCentreY), cz = col(bc::kCentreZ), cst = col(bc::kState);
  const int ct = col(bc::kFailedTension), cs = col(bc::kFailedShear), cfirst = col(bc::kStepFirst);
  const int crad = last.index(name(bc::kRadius)), cstr = last.index(name(bc::kTensileStrength));
  const int csoft = last.index(name(bc::kSoftening)), cdam = last.index(name(bc::kDamage));  // (optional)
  std::vector<BondRow> rows(last.rows);
  for (size_t i = 0; i < last.rows; ++i)
    rows[i] = {{last.at(i, cx), last.at(i, cy), last.at(i, cz)}, static_cast<int>(last.at(i, cst)),
               static_cast<int>(last.at(i, ct)), static_cast<int>(last.at(i, cs)), crad >= 0 ? last.at(i, crad) : 0,
               csoft >= 0 ? static_cast<int>(last.at(i, csoft)) : 0, cdam >= 0 ? last.at(i, cdam) : 0.0};
  const int axis = o.crack_axis[0] - 'x';
  const CrackResult c = analyse_cracks(rows, axis, o.have_plane ? &o.plane : nullptr);
  r.count("snapshot_step", static_cast<long>(last.step));
  r.count("bonds", static_cast<long>(c.bonds));
  r.count("partly_damaged", static_cast<long>(c.damaged));
  r.count("broken", static_cast<long>(c.broken));
  r.count("element_failures_tension", static_cast<long>(c.tension_elements));
  r.count("element_failures_shear", static_cast<long>(c.shear_elements));
  r.add("crack_plane_m", c.plane);
  r.add("crack_spread_m", c.spread);
  r.add("crack_spread_broken_m", c.spread_broken);
  if (crad >= 0) r.add("crack_spread_over_bond_radius", c.spread_over_size);
  r.notes.push_back(std::string("crack spread: RMS distance along ") + o.crack_axis + " of damaged and broken bonds from " +
                    (o.have_plane ? "the given plane" : "their median plane") + "; small: a straight crack, large: deviated or branched");
  // failures over time (cumulative bonds whose first failure happened by each step), by dominant mode
  std::map<long, std::pair<long, long>> by_step;
  for (size_t i = 0; i < last.rows; ++i) {
    const long first = static_cast<long>(last.at(i, cfirst));
    if (first < 0) continue;
    auto& p = by_step[first];
    (rows[i].tension >= rows[i].shear ? p.first : p.second)++;
  }
  std::vector<double> st, ten, she;
  long a = 0, b = 0;
  for (const auto& [step, p] : by_step) a += p.first, b += p.second, st.push_back(step), ten.push_back(a), she.push_back(b);
  if (!st.empty()) out.text("failures_over_time.csv", csv({"step", "bonds_failed_tension", "bonds_failed_shear"}, {&st, &ten, &she}));
  // failed bonds for ParaView: points coloured by state, mode and first-failure step
  vtkNew<vtkPoints> pts;
  vtkNew<vtkIntArray> state, mode;
  vtkNew<vtkDoubleArray> first, strength;
  state->SetName("state"), mode->SetName("mode_tension0_shear1"), first->SetName("first_failure_step"), strength->SetName("tensile_strength_Pa");
  for (size_t i = 0; i < last.rows; ++i) {
    if (rows[i].state < 1) continue;
    pts->InsertNextPoint(rows[i].x);
    state->InsertNextValue(rows[i].state);
    mode->InsertNextValue(rows[i].tension >= rows[i].shear ? 0 : 1);
    first->InsertNextValue(last.at(i, cfirst));
    strength->InsertNextValue(cstr >= 0 ? last.at(i, cstr) : 0);
  }
  // the disc of each bond when the dump has its normal and radius: ParaView draws discs from them
  // (Glyph filter, a disc source oriented by `normal` and scaled by `radius_m`)
  const int cnx = last.index(name(bc::kNormalX)), cny = last.index(name(bc::kNormalY)), cnz = last.index(name(bc::kNormalZ));
  const bool discs = cnx >= 0 && cny >= 0 && cnz >= 0 && crad >= 0;
  auto disc_arrays = [&](vtkDoubleArray* normal, vtkDoubleArray* radius) {
    normal->SetName("normal"), normal->SetNumberOfComponents(3), radius->SetName("radius_m");
  };
  auto add_disc = [&](size_t i, vtkDoubleArray* normal, vtkDoubleArray* radius) {
    const double n[3] = {last.at(i, cnx), last.at(i, cny), last.at(i, cnz)};
    normal->InsertNextTuple(n);
    radius->InsertNextValue(last.at(i, crad));
  };
  vtkNew<vtkDoubleArray> crack_normal, crack_radius;
  disc_arrays(crack_normal, crack_radius);
  if (discs)
    for (size_t i = 0; i < last.rows; ++i)
      if (rows[i].state >= 1) add_disc(i, crack_normal, crack_radius);
  if (discs) write_vtp(out, "cracks.vtp", pts, {state, mode}, {first, strength, crack_normal, crack_radius});
  else write_vtp(out, "cracks.vtp", pts, {state, mode}, {first, strength});
  // every bond: its state and local strengths (the seed's Fig. 11 strength map)
  vtkNew<vtkPoints> all;
  vtkNew<vtkIntArray> all_state;
  vtkNew<vtkDoubleArray> all_strength, all_normal, all_radius;
  all_state->SetName("state"), all_strength->SetName("tensile_strength_Pa");
  disc_arrays(all_normal, all_radius);
  for (size_t i = 0; i < last.rows; ++i) {
    all->InsertNextPoint(rows[i].x);
    all_state->InsertNextValue(rows[i].state);
    all_strength->InsertNextValue(cstr >= 0 ? last.at(i, cstr) : 0);
    if (discs) add_disc(i, all_normal, all_radius);
  }
  if (discs) write_vtp(out, "bonds.vtp", all, {all_state}, {all_strength, all_normal, all_radius});
  else write_vtp(out, "bonds.vtp", all, {all_state}, {all_strength});
  // the pictures: the crack map and the drawn strengths against the Weibull law
  if (!o.no_png && !rows.empty()) add_crack_map(rows, o, r, out);
  if (cstr >= 0) {
    std::vector<double> strengths(last.rows);
    for (size_t i = 0; i < last.rows; ++i) strengths[i] = last.at(i, cstr);
    add_strength_histogram(strengths, o, r, out);
  }
  return r;
}

// A dump of atoms (dump custom with id x y z): displacements of the last snapshot from the first,
// as a DIC-like map for ParaView (the seed compares crack paths with DIC, Fig. 15).
namespace {

// Failed and all elements of each atom's bonds in the last snapshot of a bond dump.
std::map<long, std::pair<double, double>> element_damage_by_atom(const std::string& path, const std::string& id,
                                                                   std::vector<std::string>& warnings) {
  const Snapshot last = pick_snapshot(path, -1, warnings);
  namespace bc = columns;
  auto col = [&](int column) {
    const int i = last.index(bc::dump_name(id, column));
    if (i < 0) throw ParseError(path + ":" + std::to_string(last.first_line) + ": missing column " + bc::dump_name(id, column));
    return i;
  };
  const int c1 = col(bc::kTag1), c2 = col(bc::kTag2), ci = col(bc::kIntact), ct = col(bc::kFailedTension),
            cs = col(bc::kFailedShear);
  std::map<long, std::pair<double, double>> d;
  for (size_t i = 0; i < last.rows; ++i) {
    const double failed = last.at(i, ct) + last.at(i, cs), all = failed + last.at(i, ci);
    for (int c : {c1, c2}) {
      auto& e = d[static_cast<long>(last.at(i, c))];
      e.first += failed, e.second += all;
    }
  }
  return d;
}

}  // namespace

Report atoms(const std::string& path, const PostOptions& o, Outputs& out) {
  Report r{path, "atoms", {}, {}};
  DumpReader reader(path);
  Snapshot first, snap, last;
  if (!reader.next(first)) reader.fail_no_snapshot();
  auto cols = [&](const Snapshot& sn) {
    static const char* names[4] = {"id", "x", "y", "z"};
    std::array<int, 4> c{};
    for (int k = 0; k < 4; ++k)
      if ((c[k] = sn.index(names[k])) < 0)
        throw ParseError(path + ":" + std::to_string(sn.first_line) + ": missing column " + names[k] +
                         " (dump custom ... id x y z ...)");
    return c;
  };
  const auto c0 = cols(first);
  std::map<long, std::array<double, 3>> start;
  for (size_t i = 0; i < first.rows; ++i)
    start[static_cast<long>(first.at(i, c0[0]))] = {first.at(i, c0[1]), first.at(i, c0[2]), first.at(i, c0[3])};
  last = first;
  while (reader.next(snap)) std::swap(snap, last);
  for (const auto& w : reader.warnings()) r.notes.push_back("warning: " + w);
  const auto c1 = cols(last);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkIntArray> ids;
  vtkNew<vtkDoubleArray> disp, mag;
  ids->SetName("id"), disp->SetName("displacement"), disp->SetNumberOfComponents(3), mag->SetName("displacement_magnitude");
  double umax = 0, usum = 0;
  long matched = 0;
  for (size_t i = 0; i < last.rows; ++i) {
    const auto it = start.find(static_cast<long>(last.at(i, c1[0])));
    if (it == start.end()) continue;
    const double x[3] = {last.at(i, c1[1]), last.at(i, c1[2]), last.at(i, c1[3])};
    const double u[3] = {x[0] - it->second[0], x[1] - it->second[1], x[2] - it->second[2]};
    const double m = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    pts->InsertNextPoint(x);
    ids->InsertNextValue(static_cast<int>(it->first));
    disp->InsertNextTuple(u);
    mag->InsertNextValue(m);
    umax = std::max(umax, m), usum += m, ++matched;
  }
  r.count("snapshots", static_cast<long>(reader.snapshots()));
  r.count("first_step", static_cast<long>(first.step));
  r.count("last_step", static_cast<long>(last.step));
  r.count("atoms_matched", static_cast<long>(matched));
  r.add("max_displacement_m", umax);
  r.add("mean_displacement_m", matched ? usum / matched : 0);
  // what else the dump carries, per sphere of the last snapshot, in the order of the points above
  int ctemp = -1;
  for (const char* n : {"f_Temp", "Temp", "temperature", "c_Temp"})
    if (ctemp < 0) ctemp = last.index(n);
  const int ctype = last.index("type"), crad = last.index("radius");
  vtkNew<vtkIntArray> type;
  vtkNew<vtkDoubleArray> temp, radius, damage;
  type->SetName("type"), temp->SetName("temperature_K"), radius->SetName("radius_m"), damage->SetName("damage");
  std::vector<std::string> bond_dumps;  // a bond dump among the inputs gives each sphere's damage
  for (const auto& in : o.inputs)
    if (in != path && sniff(in) == "dump" && dump_is_local(in)) bond_dumps.push_back(in);
  std::map<long, std::pair<double, double>> dmg;
  if (!bond_dumps.empty()) {
    std::vector<std::string> w;
    dmg = element_damage_by_atom(bond_dumps.front(), o.compute_id, w);
    for (const auto& x : w) r.notes.push_back("warning: " + x);
  }
  double tmin = 1e300, tmax = -1e300, tsum = 0, dsum = 0;
  long damaged = 0;
  for (size_t i = 0; i < last.rows; ++i) {
    const long id = static_cast<long>(last.at(i, c1[0]));
    if (!start.count(id)) continue;
    if (ctype >= 0) type->InsertNextValue(static_cast<int>(last.at(i, ctype)));
    if (crad >= 0) radius->InsertNextValue(last.at(i, crad));
    if (ctemp >= 0) {
      const double t = last.at(i, ctemp);
      temp->InsertNextValue(t);
      tmin = std::min(tmin, t), tmax = std::max(tmax, t), tsum += t;
    }
    if (!bond_dumps.empty()) {
      const auto it = dmg.find(id);  // failed over all elements of its bonds; 0 without a bond
      const double d = it == dmg.end() || it->second.second == 0 ? 0.0 : it->second.first / it->second.second;
      damage->InsertNextValue(d);
      dsum += d, damaged += d > 0;
    }
  }
  if (ctemp >= 0 && matched > 0) {
    r.add("temperature_min_K", tmin);
    r.add("temperature_max_K", tmax);
    r.add("temperature_mean_K", tsum / matched);
  }
  if (!bond_dumps.empty()) {
    r.count("spheres_damaged", damaged);
    r.add("damage_mean", matched ? dsum / matched : 0);
    r.notes.push_back("damage per sphere: failed over all elements of its bonds in " + bond_dumps.front());
  }
  std::vector<vtkIntArray*> iarr = {ids};
  if (ctype >= 0) iarr.push_back(type);
  std::vector<vtkDoubleArray*> darr = {disp, mag};
  if (crad >= 0) darr.push_back(radius);
  if (ctemp >= 0) darr.push_back(temp);
  if (!bond_dumps.empty()) darr.push_back(damage);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType k = 0; k < pts->GetNumberOfPoints(); ++k) verts->InsertNextCell(1, &k);
  pd->SetVerts(verts);
  for (auto* a : iarr) pd->GetPointData()->AddArray(a);
  for (auto* a : darr) pd->GetPointData()->AddArray(a);
  out.polydata("spheres.vtp", pd);
  return r;
}

// A quench series (kind "shock", examples/thermal_shock/in.shock): time, temperatures and
// element failures during a thermal shock.
Report shock(const Series& s, const PostOptions& o, Outputs& out) {
  Report r{s.path, "shock", {}, {}};
  const auto& t = s.column("time_s");
  const auto& mean = s.column("mean_T");
  const auto& ft = s.column("failures_tension");
  const auto& fsh = s.column("failures_shear");
  std::vector<double> fails(t.size());
  for (size_t i = 0; i < t.size(); ++i) fails[i] = ft[i] + fsh[i];
  if (t.empty()) throw ParseError(s.path + ": no rows");
  r.add("duration_s", t.back());
  r.add("mean_T_start_K", mean.front());
  r.add("mean_T_end_K", mean.back());
  r.count("element_failures", static_cast<long>(fails.back()));
  // the time by which half of the quench's failures had happened, and the fastest cracking
  double half = -1, rate = 0, at = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (half < 0 && fails[i] >= 0.5 * fails.back() && fails.back() > 0) half = t[i];
    if (i > 0 && t[i] > t[i - 1]) {
      const double v = (fails[i] - fails[i - 1]) / (t[i] - t[i - 1]);
      if (v > rate) rate = v, at = t[i];
    }
  }
  if (fails.back() > 0) {
    r.add("half_failures_at_s", half);
    r.add("fastest_cracking_per_s", rate);
    r.add("fastest_cracking_at_s", at);
  }
  std::vector<const std::vector<double>*> cols = {&t, &mean, &s.column("min_T"), &s.column("max_T"), &fails};
  out.text("shock.csv", csv({"time_s", "mean_T_K", "min_T_K", "max_T_K", "element_failures"}, cols));
  if (!o.no_png) {
    out.png("temperature_t.png", {{t, mean, "mean", false, false}, {t, s.column("min_T"), "min", false, false},
                                   {t, s.column("max_T"), "max", false, false}},
            "time [s]", "temperature [K]", "quench: temperatures");
    out.png("failures_t.png", {{t, fails, "", false, false}}, "time [s]", "failed elements", "quench: element failures");
  }
  return r;
}

// Retained strength against the quench temperature difference (kind "retained",
// examples/thermal_shock/run.sh): where the strength drops and how suddenly.
Report retained(const Series& s, const PostOptions& o, Outputs& out) {
  Report r{s.path, "retained", {}, {}};
  const auto& dt = s.column("dT_K");
  const auto& ratio = s.column("ratio");
  if (dt.size() < 2) throw ParseError(s.path + ": needs at least two rows (dT, strength, ratio)");
  for (size_t i = 1; i < dt.size(); ++i)
    if (!(dt[i] > dt[i - 1])) throw ParseError(s.path + ": dT_K must increase from row to row");
  // dT_c bracketed by the last dT that keeps 90 % of the strength and the next one
  size_t k = 0;
  while (k + 1 < dt.size() && ratio[k + 1] >= 0.9) ++k;
  if (k + 1 < dt.size()) {
    r.add("dT_c_above_K", dt[k]);
    r.add("dT_c_below_K", dt[k + 1]);
  } else {
    r.notes.push_back("the strength stays above 90 % up to the largest dT: no dT_c in the series");
  }
  double drop = 0, at = 0;  // the largest fall between neighbouring dT, as a fraction of the undamaged strength
  for (size_t i = 1; i < dt.size(); ++i)
    if (ratio[i - 1] - ratio[i] > drop) drop = ratio[i - 1] - ratio[i], at = dt[i];
  r.add("largest_drop", drop);
  r.add("largest_drop_at_K", at);
  r.add("retained_at_largest_dT", ratio.back());
  r.notes.push_back("dT_c between the last dT keeping 90 % of the strength and the next; largest drop: the biggest fall of the "
                    "retained fraction between neighbouring dT (one large drop: brittle; several small: gradual)");
  out.text("retained.csv", csv({"dT_K", "retained_fraction"}, {&dt, &ratio}));
  if (!o.no_png)
    out.png("retained.png", {{dt, ratio, "", false, false}}, "quench temperature difference dT [K]",
            "retained strength / undamaged", "thermal shock: retained strength");
  return r;
}

Report analyse(const std::string& in, PostOptions& o, Outputs& out) {
  const std::string what = sniff(in);
  if (what == "dump") return dump_is_local(in) ? bonds(in, o, out) : atoms(in, o, out);
  if (what == "empty") throw ParseError(in + ": empty file");
  if (what.empty()) throw ParseError(in + ":1: neither a LIGGGHTS dump ('ITEM: TIMESTEP') nor a series table ('# <kind> <columns>')");
  Series s = read_series(in);
  if (!o.kind.empty()) s.kind = o.kind;
  if (!o.given.count("--crack-axis") && s.meta.count("crack_axis")) {  // the deck says which axis the crack is normal to
    const int a = static_cast<int>(s.meta.at("crack_axis"));
    if (a >= 0 && a <= 2) o.crack_axis = std::string(1, "xyz"[a]);
  }
  take_wst_outline(s, o);
  const std::string kind = s.kind;
  if (kind.empty()) throw ParseError(in + ": a fix ave/time table does not say which test it is: give --kind tension|cyclic|wst");
  Report r;
  if (kind == "tension") r = tension(s, o, out);
  else if (kind == "cyclic") r = cyclic(s, o, out);
  else if (kind == "wst") r = wst(s, o, out);
  else if (kind == "probe") r = probe(s, out);
  else if (kind == "thermal") r = thermal(s, o, out);
  else if (kind == "shock") r = shock(s, o, out);
  else if (kind == "retained") r = retained(s, o, out);
  else throw ParseError(in + ": a series of kind '" + s.kind + "'; fjpost knows tension, cyclic, wst, probe, thermal (or give --kind)");
  for (const auto& w : s.warnings) r.notes.push_back("warning: " + w);
  return r;
}

std::vector<Report> analyse_inputs(PostOptions& o, Outputs& out, const std::function<void(const std::string&)>& say) {
  for (const auto& in : o.inputs)
    if (fs::equivalent(fs::path(in).parent_path().empty() ? "." : fs::path(in).parent_path(), out.dir()))
      throw std::runtime_error(in + ": lies in the output directory; give another --out");
  add_companion_series(o.inputs, say);
  std::vector<Report> reps;
  // tension series first: their E_ap serves a WST series of the same run
  std::vector<std::string> order;
  // then the other series (a WST series carries the groove and notch of the crack map), then dumps
  for (const auto& in : o.inputs) if (sniff(in) == "tension") order.push_back(in);
  for (const auto& in : o.inputs) if (sniff(in) != "tension" && sniff(in) != "dump") order.push_back(in);
  for (const auto& in : o.inputs) if (sniff(in) == "dump") order.push_back(in);
  for (const auto& in : order) reps.push_back(analyse(in, o, out));
  return reps;
}

}  // namespace fj::post
