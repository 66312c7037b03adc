// fjpost's report of a bond dump (compute flatjoint/local): crack counts and spread, failures over
// time, the VTK files of the cracks and of every bond, the crack map and the drawn strengths
// against the Weibull law (reports.h).
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "bond_columns.h"
#include "reports_detail.h"
#include "weibull_fit.h"

namespace fj::post {
namespace {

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
  crack_map_png(png, map, o.outline, out.titled("crack map: " + std::to_string(map.points.size()) + " damaged bonds projected along " + "xyz"[normal]));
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
                     "probability density [1/MPa]", out.titled("drawn strengths (" + std::to_string(strength.size()) + " bonds), KS distance " + num(d)));
  out.written.push_back(png);
}

// The columns of compute flatjoint/local a bond dump's snapshot has (-1: absent, optional ones).
struct BondColumns {
  int x = -1, y = -1, z = -1, state = -1, tension = -1, shear = -1, first = -1;  // required
  int radius = -1, strength = -1, softening = -1, damage = -1, nx = -1, ny = -1, nz = -1;
  bool discs() const { return nx >= 0 && ny >= 0 && nz >= 0 && radius >= 0; }
};

BondColumns bond_columns(const Snapshot& last, const std::string& path, const std::string& id) {
  namespace bc = columns;
  const auto need = [&](int column) { return required_column(last, path, bc::dump_name(id, column)); };
  const auto may = [&](int column) { return last.index(bc::dump_name(id, column)); };
  BondColumns c;
  c.x = need(bc::kCentreX), c.y = need(bc::kCentreY), c.z = need(bc::kCentreZ), c.state = need(bc::kState);
  c.tension = need(bc::kFailedTension), c.shear = need(bc::kFailedShear), c.first = need(bc::kStepFirst);
  c.radius = may(bc::kRadius), c.strength = may(bc::kTensileStrength);
  c.softening = may(bc::kSoftening), c.damage = may(bc::kDamage);
  c.nx = may(bc::kNormalX), c.ny = may(bc::kNormalY), c.nz = may(bc::kNormalZ);
  return c;
}

std::vector<BondRow> bond_rows(const Snapshot& last, const BondColumns& c) {
  std::vector<BondRow> rows(last.rows);
  for (size_t i = 0; i < last.rows; ++i)
    rows[i] = {{last.at(i, c.x), last.at(i, c.y), last.at(i, c.z)}, static_cast<int>(last.at(i, c.state)),
               static_cast<int>(last.at(i, c.tension)), static_cast<int>(last.at(i, c.shear)),
               c.radius >= 0 ? last.at(i, c.radius) : 0, c.softening >= 0 ? static_cast<int>(last.at(i, c.softening)) : 0,
               c.damage >= 0 ? last.at(i, c.damage) : 0.0};
  return rows;
}

void add_crack_counts(const std::vector<BondRow>& rows, long step, bool radius, const PostOptions& o, Report& r) {
  const int axis = o.crack_axis[0] - 'x';
  const CrackResult c = analyse_cracks(rows, axis, o.have_plane ? &o.plane : nullptr);
  r.count("snapshot_step", step);
  r.count("bonds", static_cast<long>(c.bonds));
  r.count("partly_damaged", static_cast<long>(c.damaged));
  r.count("broken", static_cast<long>(c.broken));
  r.count("element_failures_tension", static_cast<long>(c.tension_elements));
  r.count("element_failures_shear", static_cast<long>(c.shear_elements));
  r.add("crack_plane_m", c.plane);
  r.add("crack_spread_m", c.spread);
  r.add("crack_spread_broken_m", c.spread_broken);
  if (radius) r.add("crack_spread_over_bond_radius", c.spread_over_size);
  r.notes.push_back(std::string("crack spread: RMS distance along ") + o.crack_axis + " of damaged and broken bonds from " +
                    (o.have_plane ? "the given plane" : "their median plane") + "; small: a straight crack, large: deviated or branched");
}

// Cumulative bonds whose first failure happened by each step, by dominant mode (failures_over_time.csv).
void write_failures_over_time(const Snapshot& last, const std::vector<BondRow>& rows, int cfirst, Outputs& out) {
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
}

// The disc of each bond when the dump has its normal and radius: ParaView draws discs from them
// (Glyph filter, a disc source oriented by `normal` and scaled by `radius_m`).
struct Discs {
  vtkNew<vtkDoubleArray> normal, radius;
  Discs() { normal->SetName("normal"), normal->SetNumberOfComponents(3), radius->SetName("radius_m"); }
  void add(const Snapshot& last, const BondColumns& c, size_t i) {
    const double n[3] = {last.at(i, c.nx), last.at(i, c.ny), last.at(i, c.nz)};
    normal->InsertNextTuple(n);
    radius->InsertNextValue(last.at(i, c.radius));
  }
};

// The failed bonds for ParaView (cracks.vtp): points coloured by state, mode and first-failure step.
void write_cracks_vtp(const Snapshot& last, const std::vector<BondRow>& rows, const BondColumns& c, Outputs& out) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkIntArray> state, mode;
  vtkNew<vtkDoubleArray> first, strength;
  state->SetName("state"), mode->SetName("mode_tension0_shear1"), first->SetName("first_failure_step"), strength->SetName("tensile_strength_Pa");
  Discs discs;
  for (size_t i = 0; i < last.rows; ++i) {
    if (rows[i].state < 1) continue;
    pts->InsertNextPoint(rows[i].x);
    state->InsertNextValue(rows[i].state);
    mode->InsertNextValue(rows[i].tension >= rows[i].shear ? 0 : 1);
    first->InsertNextValue(last.at(i, c.first));
    strength->InsertNextValue(c.strength >= 0 ? last.at(i, c.strength) : 0);
    if (c.discs()) discs.add(last, c, i);
  }
  if (c.discs()) write_vtp(out, "cracks.vtp", pts, {state, mode}, {first, strength, discs.normal, discs.radius});
  else write_vtp(out, "cracks.vtp", pts, {state, mode}, {first, strength});
}

// Every bond (bonds.vtp): its state and local strengths (the seed's Fig. 11 strength map).
void write_bonds_vtp(const Snapshot& last, const std::vector<BondRow>& rows, const BondColumns& c, Outputs& out) {
  vtkNew<vtkPoints> all;
  vtkNew<vtkIntArray> state;
  vtkNew<vtkDoubleArray> strength;
  state->SetName("state"), strength->SetName("tensile_strength_Pa");
  Discs discs;
  for (size_t i = 0; i < last.rows; ++i) {
    all->InsertNextPoint(rows[i].x);
    state->InsertNextValue(rows[i].state);
    strength->InsertNextValue(c.strength >= 0 ? last.at(i, c.strength) : 0);
    if (c.discs()) discs.add(last, c, i);
  }
  if (c.discs()) write_vtp(out, "bonds.vtp", all, {state}, {strength, discs.normal, discs.radius});
  else write_vtp(out, "bonds.vtp", all, {state}, {strength});
}

// The frames of the crack growth: the distinct first-failure steps, at most kGrowthFrames of them
// evenly spread (the first and the last kept).
std::vector<long> growth_steps(const Snapshot& last, int cfirst) {
  std::set<long> all;
  for (size_t i = 0; i < last.rows; ++i)
    if (last.at(i, cfirst) >= 0) all.insert(static_cast<long>(last.at(i, cfirst)));
  const std::vector<long> u(all.begin(), all.end());
  if (u.size() <= kGrowthFrames) return u;
  std::vector<long> picked;
  for (size_t k = 0; k < kGrowthFrames; ++k) picked.push_back(u[(k * (u.size() - 1) + (kGrowthFrames - 1) / 2) / (kGrowthFrames - 1)]);
  return picked;
}

// One frame: the bonds whose first failure came by `step`, with their state and mode of the last snapshot.
void write_growth_frame(const Snapshot& last, const std::vector<BondRow>& rows, int cfirst, long step, const std::string& name,
                        Outputs& out) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkIntArray> state, mode;
  vtkNew<vtkDoubleArray> first;
  state->SetName("state"), mode->SetName("mode_tension0_shear1"), first->SetName("first_failure_step");
  for (size_t i = 0; i < last.rows; ++i) {
    const double f = last.at(i, cfirst);
    if (f < 0 || f > step) continue;
    pts->InsertNextPoint(rows[i].x);
    state->InsertNextValue(rows[i].state);
    mode->InsertNextValue(rows[i].tension >= rows[i].shear ? 0 : 1);
    first->InsertNextValue(f);
  }
  write_vtp(out, name, pts, {state, mode}, {first});
}

// The growth of the cracks for ParaView's time slider, replayed from the last snapshot's first-failure
// steps: crack_growth/step_<S>.vtp per frame, then crack_growth.pvd listing them with S as the time
// (written last: the collection is whole or absent). Nothing when no bond failed.
void write_crack_growth(const Snapshot& last, const std::vector<BondRow>& rows, int cfirst, Outputs& out) {
  const std::vector<long> steps = growth_steps(last, cfirst);
  if (steps.empty()) return;
  std::filesystem::create_directories(std::filesystem::path(out.dir()) / "crack_growth");
  std::string pvd = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (long step : steps) {
    char name[64];
    std::snprintf(name, sizeof name, "crack_growth/step_%010ld.vtp", step);
    write_growth_frame(last, rows, cfirst, step, name, out);
    pvd += "    <DataSet timestep=\"" + std::to_string(step) + "\" group=\"\" part=\"0\" file=\"" + name + "\"/>\n";
  }
  out.text("crack_growth.pvd", pvd + "  </Collection>\n</VTKFile>\n");
}

}  // namespace

Report bonds(const std::string& path, const PostOptions& o, Outputs& out) {
  Report r{path, "bonds", {}, {}};
  std::vector<std::string> warnings;
  const Snapshot last = pick_snapshot(path, -1, warnings);
  for (const auto& w : warnings) r.notes.push_back("warning: " + w);
  if (!last.local) throw ParseError(path + ": a dump of atoms, not of bonds (dump local of compute flatjoint/local)");
  const BondColumns c = bond_columns(last, path, o.compute_id);
  const std::vector<BondRow> rows = bond_rows(last, c);
  add_crack_counts(rows, static_cast<long>(last.step), c.radius >= 0, o, r);
  write_failures_over_time(last, rows, c.first, out);
  write_cracks_vtp(last, rows, c, out);
  write_bonds_vtp(last, rows, c, out);
  write_crack_growth(last, rows, c.first, out);
  // the pictures: the crack map and the drawn strengths against the Weibull law
  if (!o.no_png && !rows.empty()) add_crack_map(rows, o, r, out);
  if (c.strength >= 0) {
    std::vector<double> strengths(last.rows);
    for (size_t i = 0; i < last.rows; ++i) strengths[i] = last.at(i, c.strength);
    add_strength_histogram(strengths, o, r, out);
  }
  return r;
}

}  // namespace fj::post
