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
};

// Writes the PNG through OUT.part and a rename (post/lib/output.h); throws std::runtime_error when
// the data cannot be drawn (no point, a range that overflows), when PLplot aborts an operation,
// or when the file is not whole (a PNG ending in its IEND chunk). Constant data is drawn with a
// padded range.
void plot_png(const std::string& out, const std::vector<Curve>& curves, const std::string& xlabel,
              const std::string& ylabel, const std::string& title);

// One guarded PLplot session: `draw` issues the PLplot calls after plinit, into OUT.part; any
// "ABORTING OPERATION" of PLplot becomes a std::runtime_error with its message and no file. A
// fatal PLplot error (plexit) removes OUT.part and exits with status 1.
void render_png(const std::string& out, const std::function<void()>& draw);

// "" for a file that starts with the PNG signature and ends with the IEND chunk, else why not.
std::string png_problem(const std::string& path);

}  // namespace fj::post
