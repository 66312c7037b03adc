// Headless PNG plots with PLplot's pngcairo driver (no display needed); written whole or not at all.
#pragma once

#include <string>
#include <vector>

namespace fj::post {

struct Curve {
  std::vector<double> x, y;
  std::string label;     // legend text; empty: no legend entry
  bool shade = false;    // fill the area between the curve and y = 0
  bool points = false;   // draw markers instead of a line
};

// Writes the PNG through OUT.part.png and a rename; throws std::runtime_error on failure.
void plot_png(const std::string& out, const std::vector<Curve>& curves, const std::string& xlabel,
              const std::string& ylabel, const std::string& title);

}  // namespace fj::post
