#include "crack_map.h"

#include <plplot/plplot.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot.h"

namespace fj::post {
namespace {

constexpr double kMm = 1e3;  // map axes in mm (docs/fjpost.md: lengths in mm, openings in um)

// Colour map 0 slots of the map: [broken][mode] -> index; set in set_mode_colours.
constexpr PLINT kSlot[2][3] = {{4, 5, 6}, {1, 2, 3}};
constexpr PLINT kSoftening = 7;

void set_mode_colours() {
  plscol0(1, 200, 30, 30), plscol0(4, 245, 175, 175);   // tension: red, damaged light red
  plscol0(2, 30, 60, 200), plscol0(5, 170, 190, 245);   // shear: blue, damaged light blue
  plscol0(3, 20, 140, 40), plscol0(6, 165, 220, 170);   // mixed: green, damaged light green
  plscol0(8, 110, 110, 110);                             // the specimen frame: grey
  plscol0(kSoftening, 240, 170, 40);                     // softening, partly open: amber
}

void extent(const std::vector<BondRow>& bonds, int axis, double& lo, double& hi) {
  lo = 1e300, hi = -1e300;
  for (const BondRow& b : bonds) lo = std::min(lo, b.x[axis]), hi = std::max(hi, b.x[axis]);
}

void draw_polyline(const std::vector<std::array<double, 2>>& p, PLINT colour, PLFLT width) {
  std::vector<PLFLT> x, y;
  for (const auto& q : p) x.push_back(q[0] * kMm), y.push_back(q[1] * kMm);
  plcol0(colour);
  plwidth(width);
  plline(static_cast<PLINT>(x.size()), x.data(), y.data());
}

void draw_softening(const CrackMap& map) {
  std::vector<PLFLT> x, y;
  for (const MapPoint& p : map.points)
    if (p.softening) x.push_back(p.u * kMm), y.push_back(p.v * kMm);
  if (x.empty()) return;
  plcol0(kSoftening);
  plssym(0, 1.1);
  plpoin(static_cast<PLINT>(x.size()), x.data(), y.data(), 17);
  plssym(0, 1);
}

void draw_points(const CrackMap& map, bool broken, FailureMode mode) {
  std::vector<PLFLT> x, y;
  for (const MapPoint& p : map.points)
    if (!p.softening && p.broken == broken && p.mode == mode) x.push_back(p.u * kMm), y.push_back(p.v * kMm);
  if (x.empty()) return;
  plcol0(kSlot[broken][static_cast<int>(mode)]);
  plssym(0, broken ? 1.8 : 1.4);
  plpoin(static_cast<PLINT>(x.size()), x.data(), y.data(), 17);
  plssym(0, 1);
}

void map_legend(const CrackMap& map) {
  std::vector<std::string> text;
  std::vector<PLINT> colour;
  for (int broken : {1, 0})
    for (int m = 0; m < 3; ++m) {
      text.push_back(std::string(mode_name(static_cast<FailureMode>(m))) + (broken ? " broken " : " damaged ") +
                     std::to_string(map.count[broken][m]));
      colour.push_back(kSlot[broken][m]);
    }
  if (map.softening > 0) {
    text.push_back("softening " + std::to_string(map.softening));
    colour.push_back(kSoftening);
  }
  const PLINT n = static_cast<PLINT>(text.size());
  std::vector<PLINT> opt(n, PL_LEGEND_COLOR_BOX), tcol(n, 15), zero(n, 0), one(n, 1);
  std::vector<PLFLT> fone(n, 1.0), fzero(n, 0.0), half(n, 0.6);
  std::vector<const char*> t(n), sym(n, "");
  for (PLINT i = 0; i < n; ++i) t[i] = text[i].c_str();
  PLFLT w, h;
  plcol0(15);
  pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_OUTSIDE | PL_POSITION_RIGHT,
           0.02, 0.0, 0.05, 0, 15, 1, 0, 0, n, opt.data(), 1.0, 0.8, 2.0, 0.0, tcol.data(), t.data(), colour.data(),
           zero.data(), half.data(), fone.data(), zero.data(), one.data(), fone.data(), zero.data(), fzero.data(),
           zero.data(), sym.data());
}

}  // namespace

const char* mode_name(FailureMode m) {
  switch (m) {
    case FailureMode::tension: return "tension";
    case FailureMode::shear: return "shear";
    default: return "mixed";
  }
}

FailureMode failure_mode(int failed_tension, int failed_shear) {
  if (failed_tension > 0 && failed_shear > 0) return FailureMode::mixed;
  return failed_shear > 0 ? FailureMode::shear : FailureMode::tension;
}

int thinnest_axis(const std::vector<BondRow>& bonds) {
  int best = 0;
  double span[3];
  for (int a = 0; a < 3; ++a) {
    double lo, hi;
    extent(bonds, a, lo, hi);
    span[a] = hi - lo;
    if (span[a] < span[best]) best = a;
  }
  return best;
}

std::array<int, 2> map_axes(int normal) {
  if (normal == 0) return {1, 2};
  if (normal == 1) return {0, 2};
  return {0, 1};
}

std::vector<std::array<double, 2>> wst_cut_polyline(const WstOutline& w) {
  const double gl = w.centre - 0.5 * w.groove_width, gr = w.centre + 0.5 * w.groove_width;
  const double nl = w.centre - 0.5 * w.notch_width, nr = w.centre + 0.5 * w.notch_width;
  return {{gl, w.top}, {gl, w.groove_bottom}, {nl, w.groove_bottom}, {nl, w.notch_tip},
          {nr, w.notch_tip}, {nr, w.groove_bottom}, {gr, w.groove_bottom}, {gr, w.top}};
}

std::array<int, 2> MapFrame::pixel(double u, double v) const {
  const double px = vx0 + (u - u0) / (u1 - u0) * (vx1 - vx0), py = vy0 + (v - v0) / (v1 - v0) * (vy1 - vy0);
  return {static_cast<int>(std::lround(px * kWidth)), static_cast<int>(std::lround((1 - py) * kHeight))};
}

MapFrame map_frame(const std::vector<BondRow>& bonds, int normal) {
  if (bonds.empty()) throw std::runtime_error("crack map: no bonds");
  MapFrame f;
  f.normal = normal, f.axes = map_axes(normal);
  double lo[2], hi[2];
  for (int k = 0; k < 2; ++k) {
    extent(bonds, f.axes[k], lo[k], hi[k]);
    (k == 0 ? f.bu0 : f.bv0) = lo[k], (k == 0 ? f.bu1 : f.bv1) = hi[k];
    const double pad = std::max(0.03 * (hi[k] - lo[k]), 1e-9 * std::max(std::abs(lo[k]), std::abs(hi[k])) + 1e-12);
    lo[k] -= pad, hi[k] += pad;
  }
  f.u0 = lo[0], f.u1 = hi[0], f.v0 = lo[1], f.v1 = hi[1];
  // the drawing area left of the legend, in page fractions; equal scales on both axes
  const double ax0 = 0.08, ax1 = 0.70, ay0 = 0.10, ay1 = 0.90;
  const double aw = (ax1 - ax0) * MapFrame::kWidth, ah = (ay1 - ay0) * MapFrame::kHeight;
  const double scale = std::min(aw / (f.u1 - f.u0), ah / (f.v1 - f.v0));  // pixels per m
  const double pw = scale * (f.u1 - f.u0) / MapFrame::kWidth, ph = scale * (f.v1 - f.v0) / MapFrame::kHeight;
  f.vx0 = ax0 + 0.5 * ((ax1 - ax0) - pw), f.vx1 = f.vx0 + pw;
  f.vy0 = ay0 + 0.5 * ((ay1 - ay0) - ph), f.vy1 = f.vy0 + ph;
  return f;
}

CrackMap crack_map(const std::vector<BondRow>& bonds, int normal) {
  CrackMap map;
  map.frame = map_frame(bonds, normal);
  for (const BondRow& b : bonds) {  // softening only, drawn first
    if (b.state < 1 || b.tension + b.shear > 0 || b.softening == 0) continue;
    MapPoint p;
    p.u = b.x[map.frame.axes[0]], p.v = b.x[map.frame.axes[1]];
    const auto px = map.frame.pixel(p.u, p.v);
    p.column = px[0], p.row = px[1];
    p.softening = true;
    ++map.softening;
    map.points.push_back(p);
  }
  for (int broken : {0, 1})  // damaged first: the broken ones are drawn over them
    for (const BondRow& b : bonds) {
      if (b.state < 1 || (b.state >= 2) != static_cast<bool>(broken)) continue;
      if (b.tension + b.shear == 0 && b.softening > 0) continue;  // (drawn above)
      MapPoint p;
      p.u = b.x[map.frame.axes[0]], p.v = b.x[map.frame.axes[1]];
      const auto px = map.frame.pixel(p.u, p.v);
      p.column = px[0], p.row = px[1];
      p.mode = failure_mode(b.tension, b.shear), p.broken = broken;
      map.count[broken][static_cast<int>(p.mode)]++;
      map.points.push_back(p);
    }
  return map;
}

void crack_map_png(const std::string& out, const CrackMap& map, const WstOutline& wst, const std::string& title) {
  const MapFrame& f = map.frame;
  const char* names = "xyz";
  const std::string ul = std::string(1, names[f.axes[0]]) + " [mm]", vl = std::string(1, names[f.axes[1]]) + " [mm]";
  render_png(out, [&] {
    set_mode_colours();
    pladv(0);
    plvpor(f.vx0, f.vx1, f.vy0, f.vy1);
    plcol0(15);
    plot_axes(f.u0 * kMm, f.u1 * kMm, f.v0 * kMm, f.v1 * kMm);
    pllab(ul.c_str(), vl.c_str(), title.c_str());
    draw_softening(map);
    for (int broken : {0, 1})
      for (int m = 0; m < 3; ++m) draw_points(map, broken, static_cast<FailureMode>(m));
    draw_polyline({{f.bu0, f.bv0}, {f.bu1, f.bv0}, {f.bu1, f.bv1}, {f.bu0, f.bv1}, {f.bu0, f.bv0}}, 8, 1);
    if (wst.set) draw_polyline(wst_cut_polyline(wst), 15, 2);
    plwidth(1);
    map_legend(map);
  });
}

}  // namespace fj::post
