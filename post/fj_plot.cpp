// fj_plot: x-y curves from a whitespace- or comma-separated table into a PNG (PLplot, pngcairo
// driver; no display needed). Lines starting with # are skipped.
//
//   fj_plot TABLE OUT.png --x 2 --y 3 [--xlabel ...] [--ylabel ...] [--title ...]
//           [--xscale 1] [--yscale 1] [--also TABLE2 --also TABLE3 ...] [--label A --label B ...]
//   --also adds curves from more tables (same columns); --label names the curves in a legend.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "plot.h"

int main(int argc, char** argv) {
  CLI::App app{"fj_plot: a curve from a table -> PNG"};
  std::string table, out, xlabel = "x", ylabel = "y", title = "";
  std::vector<std::string> also, labels;
  int cx = 1, cy = 2;
  double xs = 1, ys = 1;
  app.add_option("table", table, "table file")->required()->check(CLI::ExistingFile);
  app.add_option("out", out, "PNG file to write")->required();
  app.add_option("--x", cx, "column of x (1-based)")->check(CLI::PositiveNumber);
  app.add_option("--y", cy, "column of y (1-based)")->check(CLI::PositiveNumber);
  app.add_option("--xlabel", xlabel);
  app.add_option("--ylabel", ylabel);
  app.add_option("--title", title);
  app.add_option("--xscale", xs, "multiply x by this");
  app.add_option("--yscale", ys, "multiply y by this");
  app.add_option("--also", also, "another table to draw with the same columns (repeatable)")->check(CLI::ExistingFile);
  app.add_option("--label", labels, "legend text of each curve in order (repeatable)");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<std::string> tables{table};
    tables.insert(tables.end(), also.begin(), also.end());
    if (!labels.empty() && labels.size() != tables.size())
      throw std::runtime_error("--label given " + std::to_string(labels.size()) + " times for " +
                               std::to_string(tables.size()) + " curves");
    for (const auto& t : tables)
      if (out == t) throw std::runtime_error(out + ": would overwrite the input");
    std::vector<std::vector<double>> xs_all, ys_all;
    for (const auto& name : tables) {
    std::ifstream in(name);
    std::vector<double> x, y;
    std::string line;
    long ln = 0;
    while (std::getline(in, line)) {
      ++ln;
      if (line.empty() || line[0] == '#') continue;
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream s(line);
      std::vector<double> v;
      double d;
      while (s >> d) v.push_back(d);
      if (static_cast<int>(v.size()) < std::max(cx, cy))
        throw std::runtime_error(name + ":" + std::to_string(ln) + ": fewer than " + std::to_string(std::max(cx, cy)) +
                                 " numbers");
      x.push_back(v[cx - 1] * xs);
      y.push_back(v[cy - 1] * ys);
    }
    if (x.size() < 2) throw std::runtime_error(name + ": fewer than 2 data lines");
    xs_all.push_back(std::move(x));
    ys_all.push_back(std::move(y));
    }
    std::vector<fj::post::Curve> curves;
    size_t points = 0;
    for (size_t c = 0; c < xs_all.size(); ++c) {
      points += xs_all[c].size();
      curves.push_back({xs_all[c], ys_all[c], labels.empty() ? "" : labels[c], false, false});
    }
    fj::post::plot_png(out, curves, xlabel, ylabel, title);  // post/lib/plot.h
    printf("fj_plot: %zu points -> %s\n", points, out.c_str());
  } catch (const std::exception& e) {
    fprintf(stderr, "fj_plot: %s\n", e.what());
    return 1;
  }
  return 0;
}
