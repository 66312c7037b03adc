// fjpost's thermal reports: dilatometry series, quench series and retained strength against dT
// (reports.h; formulas in analysis.h).
#include <cmath>

#include "reports_detail.h"

namespace fj::post {
namespace {

// Each branch's rows (those with a finite y) as a curve labelled "heating 300 -> 1500 K" or
// "cooling 1500 -> 300 K"; the whole series unlabelled when it has no branch.
std::vector<Curve> branch_curves(const DilatometryResult& d, const std::vector<double>& x, const std::vector<double>& y,
                                 double yscale) {
  std::vector<Curve> cs;
  const auto rows = [&](size_t first, size_t last, const std::string& label) {
    Curve c{{}, {}, label, false, false};
    for (size_t i = first; i <= last && i < x.size(); ++i)
      if (std::isfinite(y[i])) c.x.push_back(x[i]), c.y.push_back(y[i] * yscale);
    if (!c.x.empty()) cs.push_back(std::move(c));
  };
  for (const ThermalBranch& b : d.branches)
    rows(b.first, b.last, std::string(b.heating ? "heating " : "cooling ") + num(b.t_from) + " -> " + num(b.t_to) + " K");
  if (cs.empty() && !x.empty()) rows(0, x.size() - 1, "");
  return cs;
}

void thermal_plots(const Series& s, const DilatometryResult& d, Outputs& out) {
  const auto& t = s.column("temperature");
  out.png("strain_T.png", branch_curves(d, t, s.column("strain"), 1), "temperature [K]", "thermal strain", "dilatometry");
  out.png("alpha_T.png", branch_curves(d, t, d.alpha, 1e6), "temperature [K]", "alpha [1e-6/K]", "expansion coefficient");
  if (s.has("failed_elements"))
    out.png("damage_T.png", branch_curves(d, t, s.column("failed_elements"), 1), "temperature [K]", "failed elements",
            "damage against temperature");
}

}  // namespace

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
  if (!o.no_png) thermal_plots(s, d, out);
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
}  // namespace fj::post
