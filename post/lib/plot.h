// Headless PNG plots with PLplot's pngcairo driver (no display needed); written whole or not at all.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace fj::post {

struct Curve {
  std::vector<double> x, y;
  std::string label;     // legend text; empty: no legend entry
  bool shade = false;    // fill the area between the curve and y = 0
  bool points = false;   // draw markers instead of a line
  bool markers = true;   // a line with a marker on its points (at most kMarkers of them); false: a model
                         // line (a fit, a law), drawn dashed
  int colour = -1;       // PLplot colour map 0 index; -1: the next of kColours
  std::vector<double> yerr = {};  // half-widths of vertical error bars at the points (empty: none)
};

inline constexpr int kColours[6] = {9, 1, 3, 8, 12, 13};  // blue, red, green, brown, pink, grey-blue
// automatic: the corner whose legend box covers the fewest points of the curves (legend_corner).
enum class LegendAt { top_right, bottom_right, top_left, bottom_left, automatic };

inline constexpr size_t kMarkers = 80;  // markers per curve: every point up to this, else evenly spread

// Axis numbers as plain decimals ("0.205", "5000", not "2.05 x10^-1"): PLplot's custom label
// function; a value within 1e-9 of the axis span from zero prints "0".
std::string axis_number(double value, double span);

// Axis limits of data over [lo, hi]: 5 % of the span added on each side; a span below kFlatSpan of
// the values' magnitude (a constant series, rounding) is drawn as its middle +- kFlatHalfRange of
// the magnitude ([-1, 1] for zeros), not magnified. Throws for a range that overflows.
inline constexpr double kFlatSpan = 1e-2, kFlatHalfRange = 0.05;
std::array<double, 2> axis_limits(double lo, double hi);

// The interval between major ticks over `span` (PLplot's own choice: 1, 2 or 5 x 10^n, 3 to 7 ticks).
double axis_tick(double span);
// Characters of the longest tick label over the window [lo, hi] (plain numbers, axis_number).
size_t widest_tick_label(double lo, double hi);
// Where the y label goes: its distance from the axis in character heights, clear of tick labels
// `chars` wide (PLplot's own 5 unless they are wider).
double ylabel_offset(size_t chars);

// The corner for a legend box of box_w x box_h (fractions of the viewport) over the curves in the
// window {x0, x1, y0, y1}: the one whose box covers the fewest points along the curves (lines
// sampled between their points); ties in the order top right, top left, bottom right, bottom left.
LegendAt legend_corner(const std::vector<Curve>& curves, const std::array<double, 4>& window, double box_w, double box_h);

// The frame of a plot: the standard viewport (its left margin widened for long tick labels), the
// axes, the labels (the y label clear of the tick labels) and the title.
void plot_frame(double x0, double x1, double y0, double y1, const std::string& xlabel = "", const std::string& ylabel = "",
                const std::string& title = "");
// In the current viewport: window [x0, x1] x [y0, y1] and a box with plain axis numbers.
void plot_axes(double x0, double x1, double y0, double y1);

// Writes the PNG through OUT.part and a rename (post/lib/output.h); throws std::runtime_error when
// the data cannot be drawn (no point, a range that overflows), when PLplot aborts an operation,
// or when the file is not whole (a PNG ending in its IEND chunk). Constant data is drawn with a
// padded range.
void plot_png(const std::string& out, const std::vector<Curve>& curves, const std::string& xlabel,
              const std::string& ylabel, const std::string& title, LegendAt legend = LegendAt::automatic,
              double headroom = 0);  // headroom: the y range grows by this fraction of the data's span above (room for the legend)

// A histogram as filled bars [low_i, high_i] x [0, height_i] (light blue, outlined) under the
// curves of `over` (e.g. a law's density); written like plot_png.
void plot_histogram_png(const std::string& out, const std::vector<double>& low, const std::vector<double>& high,
                        const std::vector<double>& height, const std::vector<Curve>& over, const std::string& xlabel,
                        const std::string& ylabel, const std::string& title);

// One guarded PLplot session: `draw` issues the PLplot calls after plinit, into OUT.part; any
// "ABORTING OPERATION" of PLplot becomes a std::runtime_error with its message and no file. A
// fatal PLplot error (plexit) removes OUT.part and exits with status 1.
void render_png(const std::string& out, const std::function<void()>& draw);

// "" for a file that starts with the PNG signature and ends with the IEND chunk, else why not.
std::string png_problem(const std::string& path);

}  // namespace fj::post
