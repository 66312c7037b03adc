// Headless PNG plots with PLplot's pngcairo driver (no display needed); written whole or not at all.
#pragma once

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
enum class LegendAt { top_right, bottom_right, top_left };

inline constexpr size_t kMarkers = 80;  // markers per curve: every point up to this, else evenly spread

// Axis numbers as plain decimals ("0.205", "5000", not "2.05 x10^-1"): PLplot's custom label
// function; a value within 1e-9 of the axis span from zero prints "0".
std::string axis_number(double value, double span);

// The frame of a plot: the standard viewport, then plot_axes.
void plot_frame(double x0, double x1, double y0, double y1);
// In the current viewport: window [x0, x1] x [y0, y1] and a box with plain axis numbers.
void plot_axes(double x0, double x1, double y0, double y1);

// Writes the PNG through OUT.part and a rename (post/lib/output.h); throws std::runtime_error when
// the data cannot be drawn (no point, a range that overflows), when PLplot aborts an operation,
// or when the file is not whole (a PNG ending in its IEND chunk). Constant data is drawn with a
// padded range.
void plot_png(const std::string& out, const std::vector<Curve>& curves, const std::string& xlabel,
              const std::string& ylabel, const std::string& title, LegendAt legend = LegendAt::top_right,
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
