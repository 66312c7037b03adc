// fj_plot: x-y curves from a whitespace- or comma-separated table into a PNG (PLplot, pngcairo
// driver; no display needed). Lines starting with # are skipped. Reads with post/lib's readers
// (file:line and column in every error); the PNG is whole or absent (plot.h, output.h).
//
//   fj_plot TABLE OUT.png --x 2 --y 3 [--xlabel ...] [--ylabel ...] [--title ...]
//           [--xscale 1] [--yscale 1] [--also TABLE2 --also TABLE3 ...] [--label A --label B ...]
//           [--yerr COLUMN] [--dashed TABLE ...] [--legend top-right|top-left|bottom-right] [--headroom F]
//   --also adds curves from more tables (same columns); --label names the curves in a legend (the
//   tables', then the dashed ones'); --yerr draws y -+ that column (scaled as y) as error bars on
//   the tables' points; --dashed adds model lines (a fit, a law: dashed, no markers, no bars).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli.h"
#include "output.h"
#include "plot.h"
#include "readers.h"

namespace {

struct Columns {
  int x = 1, y = 2;         // 1-based
  int yerr = 0;             // 1-based column of error half-widths; 0: none
  double xs = 1, ys = 1;    // scale factors
};

// One curve from a table: columns x and y, scaled; errors name file:line.
fj::post::Curve read_curve(const std::string& name, const Columns& c) {
  fj::post::Curve cv;
  std::vector<std::string> warnings;
  const int need = std::max({c.x, c.y, c.yerr});
  fj::post::read_rows(name, [&](const std::vector<double>& v, long line) {
    const std::string at = name + ":" + std::to_string(line) + ": ";
    if (static_cast<int>(v.size()) < need) throw std::runtime_error(at + "fewer than " + std::to_string(need) + " numbers");
    const double x = v[c.x - 1] * c.xs, y = v[c.y - 1] * c.ys;
    if (!std::isfinite(x) || !std::isfinite(y))
      throw std::runtime_error(at + "a value times --xscale / --yscale is not a finite number");
    cv.x.push_back(x), cv.y.push_back(y);
    if (c.yerr > 0) {
      const double e = v[c.yerr - 1] * std::abs(c.ys);  // a half-width: a negative --yscale flips y, not the bar
      if (!std::isfinite(e) || e < 0) throw std::runtime_error(at + "the --yerr value times --yscale is not a finite number >= 0");
      cv.yerr.push_back(e);
    }
  }, warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "fj_plot: warning: %s\n", w.c_str());
  if (cv.x.size() < 2) throw std::runtime_error(name + ": fewer than 2 data lines");
  return cv;
}

}  // namespace

int main(int argc, char** argv) {
  fj::post::ignore_file_size_signal();
  CLI::App app{"fj_plot: a curve from a table -> PNG"};
  std::string table, out, xlabel = "x", ylabel = "y", title = "";
  std::vector<std::string> also, dashed, labels;
  Columns c;
  const auto scale = fj::post::cli::finite(-1e30, 1e30);
  app.add_option("table", table, "table file")->required()->check(CLI::ExistingFile);
  app.add_option("out", out, "PNG file to write")->required();
  app.add_option("--x", c.x, "column of x (1-based)")->check(CLI::Range(1, 10000));
  app.add_option("--y", c.y, "column of y (1-based)")->check(CLI::Range(1, 10000));
  app.add_option("--xlabel", xlabel);
  app.add_option("--ylabel", ylabel);
  app.add_option("--title", title);
  app.add_option("--xscale", c.xs, "multiply x by this")->check(scale);
  app.add_option("--yscale", c.ys, "multiply y by this")->check(scale);
  app.add_option("--also", also, "another table to draw with the same columns (repeatable)")->check(CLI::ExistingFile);
  app.add_option("--label", labels, "legend text of each curve in order, the dashed ones last (repeatable)");
  std::string legend_at = "top-right";
  app.add_option("--legend", legend_at, "where the legend goes")->check(CLI::IsMember({"top-right", "top-left", "bottom-right"}));
  double headroom = 0;
  app.add_option("--headroom", headroom, "grow the y range above the data by this fraction of its span (room for the legend)")
      ->check(CLI::Range(0.0, 5.0));
  app.add_option("--yerr", c.yerr, "column of error-bar half-widths (1-based; scaled by --yscale)")->check(CLI::Range(1, 10000));
  app.add_option("--dashed", dashed, "a table drawn as a dashed model line, same columns, no error bars (repeatable)")->check(CLI::ExistingFile);
  if (const int status = fj::post::cli::parse(app, argc, argv, "fj_plot"); status >= 0) return status;
  try {
    std::vector<std::string> tables{table};
    tables.insert(tables.end(), also.begin(), also.end());
    const size_t solid = tables.size();
    tables.insert(tables.end(), dashed.begin(), dashed.end());
    if (!labels.empty() && labels.size() != tables.size())
      throw std::runtime_error("--label given " + std::to_string(labels.size()) + " times for " +
                               std::to_string(tables.size()) + " curves");
    for (const auto& t : tables)
      if (fj::post::same_file(out, t)) throw std::runtime_error(out + ": would overwrite the input");
    std::vector<fj::post::Curve> curves;
    size_t points = 0;
    for (size_t k = 0; k < tables.size(); ++k) {
      Columns ck = c;
      if (k >= solid) ck.yerr = 0;
      curves.push_back(read_curve(tables[k], ck));
      curves.back().label = labels.empty() ? "" : labels[k];
      if (k >= solid) curves.back().markers = false, curves.back().colour = fj::post::kColours[(k - solid) % 6];
      points += curves.back().x.size();
    }
    const auto where = legend_at == "top-left" ? fj::post::LegendAt::top_left
                       : legend_at == "bottom-right" ? fj::post::LegendAt::bottom_right : fj::post::LegendAt::top_right;
    fj::post::plot_png(out, curves, xlabel, ylabel, title, where, headroom);  // post/lib/plot.h
    std::printf("fj_plot: %zu points -> %s\n", points, out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fj_plot: %s\n", e.what());
    return 1;
  }
  return fj::post::finish("fj_plot", 0);
}
