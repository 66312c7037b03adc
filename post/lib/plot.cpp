#include "plot.h"

#include <plplot/plplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "output.h"

namespace fj::post {
namespace {

// PLplot reports through C callbacks: the session's state lives here (one plot at a time).
std::string g_part;     // the file PLplot is writing, removed on a fatal error
std::string g_aborted;  // messages of aborted operations in this session

void on_abort(PLCHAR_VECTOR message) {
  if (!g_aborted.empty()) g_aborted += "; ";
  g_aborted += message ? message : "(no message)";
}

int on_exit(PLCHAR_VECTOR message) {
  if (!g_part.empty()) std::remove(g_part.c_str());
  std::fprintf(stderr, "PLplot: %s: fatal error, no PNG written\n", message ? message : "");
  return 1;  // plexit then ends the process with this status
}

// Axis limits of [lo, hi] (axis_limits), or an error naming the axis when the range overflows.
void limits(double lo, double hi, double& a, double& b, const char* axis) {
  const double mag = std::max(std::abs(lo), std::abs(hi));
  if (!std::isfinite(hi - lo) || !std::isfinite(1.2 * mag))
    throw std::runtime_error(std::string(axis) + " values span " + std::to_string(lo) + " to " + std::to_string(hi) +
                             ": too wide to draw (allowed magnitudes up to 1e307)");
  const auto ab = axis_limits(lo, hi);
  a = ab[0], b = ab[1];
}

void legend(const std::vector<std::string>& labels, const std::vector<PLINT>& lcol, const std::vector<PLINT>& lsty,
            LegendAt where) {
  const PLINT n = static_cast<PLINT>(labels.size());
  std::vector<PLINT> opt(n, PL_LEGEND_LINE), tcol(n, 15), zero(n, 0);
  std::vector<PLFLT> lwid(n, 2), fzero(n, 0);
  std::vector<const char*> text(n), sym(n, "");
  for (PLINT c = 0; c < n; ++c) text[c] = labels[c].c_str();
  PLFLT w, h;
  plcol0(15);
  const bool left = where == LegendAt::top_left || where == LegendAt::bottom_left;
  const bool bottom = where == LegendAt::bottom_right || where == LegendAt::bottom_left;
  pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, (left ? PL_POSITION_LEFT : PL_POSITION_RIGHT) | (bottom ? PL_POSITION_BOTTOM : PL_POSITION_TOP), 0.02, 0.02,
           0.1, 0, 15, 1, 0, 0, n, opt.data(), 1.0, 1.0, 2.0, 1.0, tcol.data(), text.data(), zero.data(),
           zero.data(), fzero.data(), fzero.data(), lcol.data(), lsty.data(), lwid.data(), zero.data(), fzero.data(),
           zero.data(), sym.data());
}

// The spans of the current plot's axes, for the label function (one plot at a time).
double g_span[2] = {1, 1};

void plain_label(PLINT axis, PLFLT value, PLCHAR_NC_VECTOR text, PLINT length, PLPointer) {
  const std::string t = axis_number(value, g_span[axis == PL_Y_AXIS ? 1 : 0]);
  std::snprintf(text, static_cast<size_t>(length), "%s", t.c_str());
}

// Markers on at most kMarkers points of a curve, evenly spread (the first and last included).
void draw_markers(const Curve& cv) {
  const size_t n = cv.x.size();
  const size_t stride = n <= kMarkers ? 1 : (n + kMarkers - 1) / kMarkers;
  std::vector<PLFLT> mx, my;
  for (size_t i = 0; i < n; i += stride) mx.push_back(cv.x[i]), my.push_back(cv.y[i]);
  if (n > 0 && (n - 1) % stride != 0) mx.push_back(cv.x.back()), my.push_back(cv.y.back());
  plssym(0, mx.size() <= 30 ? 1.2 : 0.7);  // visible on a few points, not a blob on many
  plpoin(static_cast<PLINT>(mx.size()), mx.data(), my.data(), 17);
  plssym(0, 1);
}

// Vertical bars y -+ yerr at every point, with end ticks (PLplot's plerry).
void draw_error_bars(const Curve& cv) {
  std::vector<PLFLT> x, lo, hi;  // a zero half-width (e.g. one sample) draws no bar
  for (size_t i = 0; i < std::min(cv.x.size(), cv.yerr.size()); ++i)
    if (cv.yerr[i] > 0) x.push_back(cv.x[i]), lo.push_back(cv.y[i] - cv.yerr[i]), hi.push_back(cv.y[i] + cv.yerr[i]);
  if (x.empty()) return;
  plsmin(0, 2.0);
  plerry(static_cast<PLINT>(x.size()), x.data(), lo.data(), hi.data());
  plsmin(0, 1.0);
}

// The legend box of `labels` in fractions of the current viewport (an estimate: 0.8 character
// heights per character, a line sample of 4 and 1.6 character heights per entry).
std::array<double, 2> legend_box(const std::vector<std::string>& labels) {
  PLFLT def, ht, vx0, vx1, vy0, vy1, px0, px1, py0, py1;
  plgchr(&def, &ht);
  plgvpd(&vx0, &vx1, &vy0, &vy1);
  plgspa(&px0, &px1, &py0, &py1);
  size_t chars = 0;
  for (const auto& l : labels) chars = std::max(chars, l.size());
  const double w_mm = (vx1 - vx0) * (px1 - px0), h_mm = (vy1 - vy0) * (py1 - py0);
  return {(5.0 + 0.8 * chars) * ht / w_mm, (0.6 + 1.6 * labels.size()) * ht / h_mm};
}

void draw_curves(const std::vector<Curve>& curves, LegendAt where, const std::array<double, 4>& window) {
  plwidth(2);
  std::vector<std::string> labels;
  std::vector<PLINT> lcol, lsty;
  for (size_t c = 0; c < curves.size(); ++c) {
    const Curve& cv = curves[c];
    const PLINT n = static_cast<PLINT>(cv.x.size());
    if (cv.shade && n > 1) {
      std::vector<PLFLT> px(cv.x.begin(), cv.x.end()), py(cv.y.begin(), cv.y.end());
      px.push_back(cv.x.back()), py.push_back(0), px.push_back(cv.x.front()), py.push_back(0);
      plcol0(7);
      plfill(static_cast<PLINT>(px.size()), px.data(), py.data());
    }
    const PLINT colour = cv.colour >= 0 ? cv.colour : kColours[c % 6];
    plcol0(colour);
    if (cv.points) {
      plpoin(n, cv.x.data(), cv.y.data(), 17);
    } else if (!cv.markers) {
      pllsty(2);  // a model line (fit, law): dashed, no markers
      plline(n, cv.x.data(), cv.y.data());
      pllsty(1);
    } else {
      plline(n, cv.x.data(), cv.y.data());
      draw_markers(cv);
    }
    if (!cv.yerr.empty()) draw_error_bars(cv);
    if (!cv.label.empty()) labels.push_back(cv.label), lcol.push_back(colour), lsty.push_back(cv.markers ? 1 : 2);
  }
  if (labels.empty()) return;
  if (where == LegendAt::automatic) {
    const auto box = legend_box(labels);
    where = legend_corner(curves, window, box[0], box[1]);
  }
  legend(labels, lcol, lsty, where);
}

// Points along a curve in window fractions: its points and 8 samples on each segment between them.
std::vector<std::array<double, 2>> curve_samples(const Curve& c, const std::array<double, 4>& w) {
  std::vector<std::array<double, 2>> p;
  const double sx = w[1] - w[0], sy = w[3] - w[2];
  const auto at = [&](double x, double y) { p.push_back({(x - w[0]) / sx, (y - w[2]) / sy}); };
  for (size_t i = 0; i < c.x.size(); ++i) {
    at(c.x[i], c.y[i]);
    if (i + 1 == c.x.size() || c.points) continue;
    for (int k = 1; k < 8; ++k) at(c.x[i] + (c.x[i + 1] - c.x[i]) * k / 8.0, c.y[i] + (c.y[i + 1] - c.y[i]) * k / 8.0);
  }
  return p;
}

}  // namespace

std::string axis_number(double value, double span) {
  if (std::abs(value) <= 1e-9 * std::abs(span)) return "0";
  // fixed-point with two decimals more than the span needs (ticks are a tenth of it or more),
  // trailing zeros dropped: 5e-05 over a span of 2.5e-4 prints "0.00005"
  const double s = std::abs(span) > 0 ? std::abs(span) : std::abs(value);
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(s))) + 2, 0, 15);
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, value);
  std::string t = b;
  if (t.find('.') != std::string::npos) {
    t.erase(t.find_last_not_of('0') + 1);
    if (t.back() == '.') t.pop_back();
  }
  return t == "-0" ? "0" : t;
}

std::array<double, 2> axis_limits(double lo, double hi) {
  const double span = hi - lo, mag = std::max(std::abs(lo), std::abs(hi));
  if (mag == 0) return {-1, 1};
  if (span < kFlatSpan * mag) {
    const double mid = 0.5 * (lo + hi), half = kFlatHalfRange * mag;
    return {mid - half, mid + half};
  }
  return {lo - 0.05 * span, hi + 0.05 * span};
}

double axis_tick(double span) {
  double t1 = std::log10(std::abs(span));
  int np = static_cast<int>(std::floor(t1));
  t1 -= np;
  double t2 = 2;  // pldtik's steps: 2 above log10(6), 1 above log10(3), 5 / 10 above log10(1.5), else 2 / 10
  if (t1 > 0.7781512503) t2 = 2;
  else if (t1 > 0.4771212549) t2 = 1;
  else if (t1 > 0.1760912591) t2 = 5, --np;
  else t2 = 2, --np;
  return t2 * std::pow(10.0, np);
}

size_t widest_tick_label(double lo, double hi) {
  const double span = hi - lo, tick = axis_tick(span);
  size_t widest = 0;
  const double first = std::ceil(lo / tick - 1e-9);
  for (int k = 0; k < 100 && (first + k) * tick <= hi + 1e-9 * std::abs(tick); ++k)
    widest = std::max(widest, axis_number((first + k) * tick, span).size());
  return widest;
}

double ylabel_offset(size_t chars) { return std::max(5.0, 1.5 + 0.8 * static_cast<double>(chars)); }

LegendAt legend_corner(const std::vector<Curve>& curves, const std::array<double, 4>& window, double box_w, double box_h) {
  const LegendAt order[4] = {LegendAt::top_right, LegendAt::top_left, LegendAt::bottom_right, LegendAt::bottom_left};
  long covered[4] = {0, 0, 0, 0};
  const double m = 0.02;  // the legend's offset from the frame (pllegend's 0.02)
  for (const Curve& c : curves)
    for (const auto& p : curve_samples(c, window)) {
      const bool right = p[0] >= 1 - m - box_w && p[0] <= 1, left = p[0] >= 0 && p[0] <= m + box_w;
      const bool top = p[1] >= 1 - m - box_h && p[1] <= 1, bottom = p[1] >= 0 && p[1] <= m + box_h;
      covered[0] += right && top, covered[1] += left && top, covered[2] += right && bottom, covered[3] += left && bottom;
    }
  int best = 0;
  for (int k = 1; k < 4; ++k)
    if (covered[k] < covered[best]) best = k;
  return order[best];
}

void plot_frame(double x0, double x1, double y0, double y1, const std::string& xlabel, const std::string& ylabel,
                const std::string& title) {
  pladv(0);
  plvsta();
  const double disp = ylabel_offset(widest_tick_label(y0, y1));
  PLFLT def, ht, vx0, vx1, vy0, vy1, px0, px1, py0, py1;
  plgchr(&def, &ht);
  plgvpd(&vx0, &vx1, &vy0, &vy1);
  plgspa(&px0, &px1, &py0, &py1);
  const double left = (disp + 1.5) * ht / (px1 - px0);  // room for the y label left of the axis
  if (left > vx0) plvpor(left, vx1, vy0, vy1);
  plot_axes(x0, x1, y0, y1);
  plmtex("b", 3.2, 0.5, 0.5, xlabel.c_str());
  plmtex("t", 2.0, 0.5, 0.5, title.c_str());
  plmtex("l", disp, 0.5, 0.5, ylabel.c_str());
}

void plot_axes(double x0, double x1, double y0, double y1) {
  g_span[0] = x1 - x0, g_span[1] = y1 - y0;
  plwind(x0, x1, y0, y1);
  plslabelfunc(plain_label, nullptr);
  plbox("bcnsto", axis_tick(x1 - x0), 0, "bcnstvo", axis_tick(y1 - y0), 0);
}

std::string png_problem(const std::string& path) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static const unsigned char iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) return "PLplot wrote no file";
  const std::streamoff size = f.tellg();
  char head[8] = {}, tail[12] = {};
  if (size < 20) return "PLplot wrote " + std::to_string(size) + " bytes, not a PNG";
  f.seekg(0), f.read(head, 8);
  f.seekg(size - 12), f.read(tail, 12);
  if (!f || std::memcmp(head, sig, 8) != 0) return "not a PNG";
  if (std::memcmp(tail, iend, 12) != 0) return "the PNG is cut short, without its IEND chunk: a full disk?";
  return "";
}

void render_png(const std::string& out, const std::function<void()>& draw) {
  WholeFile file(out);  // creates OUT.part: a path PLplot could not open fails here, not in plexit
  file.release();
  g_part = file.part(), g_aborted.clear();
  plsabort(on_abort);
  plsexit(on_exit);
  plsdev("pngcairo");
  plsfnam(file.part().c_str());
  plspage(0, 0, 900, 650, 0, 0);
  plscolbg(255, 255, 255);
  plscol0(15, 0, 0, 0);       // axes and labels in black on the white background
  plscol0(7, 200, 215, 240);  // light blue for shaded areas
  plinit();
  plcol0(15);
  draw();
  plend();
  g_part.clear();
  const std::string aborted = g_aborted;
  plsabort(nullptr);
  plsexit(nullptr);
  file.commit_checked(aborted.empty() ? png_problem(file.part()) : "PLplot aborted: " + aborted);
}

void plot_png(const std::string& out, const std::vector<Curve>& curves, const std::string& xlabel,
              const std::string& ylabel, const std::string& title, LegendAt where, double headroom) {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  bool any = false;
  for (const Curve& c : curves)
    for (size_t i = 0; i < c.x.size(); ++i) {
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i]))
        throw std::runtime_error(out + ": point " + std::to_string(i + 1) + " of a curve is not finite");
      const double e = i < c.yerr.size() ? std::abs(c.yerr[i]) : 0.0;
      if (!std::isfinite(e)) throw std::runtime_error(out + ": error bar " + std::to_string(i + 1) + " of a curve is not finite");
      lo[0] = std::min(lo[0], c.x[i]), hi[0] = std::max(hi[0], c.x[i]);
      lo[1] = std::min(lo[1], c.y[i] - e), hi[1] = std::max(hi[1], c.y[i] + e);
      any = true;
    }
  if (!any) throw std::runtime_error(out + ": nothing to plot");
  if (curves.front().shade) lo[1] = std::min(lo[1], 0.0);
  hi[1] += headroom * (hi[1] - lo[1]);
  double x0, x1, y0, y1;
  limits(lo[0], hi[0], x0, x1, (out + ": x").c_str());
  limits(lo[1], hi[1], y0, y1, (out + ": y").c_str());
  render_png(out, [&] {
    plot_frame(x0, x1, y0, y1, xlabel, ylabel, title);
    draw_curves(curves, where, {x0, x1, y0, y1});
  });
}

void plot_histogram_png(const std::string& out, const std::vector<double>& low, const std::vector<double>& high,
                        const std::vector<double>& height, const std::vector<Curve>& over, const std::string& xlabel,
                        const std::string& ylabel, const std::string& title) {
  if (low.empty() || low.size() != high.size() || low.size() != height.size())
    throw std::runtime_error(out + ": a histogram needs as many bin edges as heights, at least one");
  double lo[2] = {low.front(), 0}, hi[2] = {high.back(), 0};
  for (double h : height) hi[1] = std::max(hi[1], h);
  for (const Curve& c : over)
    for (size_t i = 0; i < c.x.size(); ++i) {
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i]))
        throw std::runtime_error(out + ": point " + std::to_string(i + 1) + " of a curve is not finite");
      lo[0] = std::min(lo[0], c.x[i]), hi[0] = std::max(hi[0], c.x[i]), hi[1] = std::max(hi[1], c.y[i]);
    }
  double x0, x1, y0, y1;
  limits(lo[0], hi[0], x0, x1, (out + ": x").c_str());
  limits(0, hi[1], y0, y1, (out + ": y").c_str());
  render_png(out, [&] {
    plot_frame(x0, x1, 0, y1, xlabel, ylabel, title);
    for (size_t b = 0; b < low.size(); ++b) {
      PLFLT bx[4] = {low[b], low[b], high[b], high[b]}, by[4] = {0, height[b], height[b], 0};
      plcol0(7);
      plfill(4, bx, by);
      plcol0(15);
      plwidth(1);
      plline(4, bx, by);
    }
    draw_curves(over, LegendAt::top_right, {x0, x1, 0, y1});
  });
}

}  // namespace fj::post
