// fj_plot: x-y curves from a whitespace- or comma-separated table into a PNG (PLplot, pngcairo
// driver; no display needed). Lines starting with # are skipped.
//
//   fj_plot TABLE OUT.png --x 2 --y 3 [--xlabel ...] [--ylabel ...] [--title ...]
//           [--xscale 1] [--yscale 1] [--also TABLE2 --also TABLE3 ...] [--label A --label B ...]
//   --also adds curves from more tables (same columns); --label names the curves in a legend.
#include <CLI/CLI.hpp>
#include <plplot/plplot.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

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
    std::vector<std::vector<PLFLT>> xs_all, ys_all;
    for (const auto& name : tables) {
    std::ifstream in(name);
    std::vector<PLFLT> x, y;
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
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (size_t c = 0; c < xs_all.size(); ++c) {
      const auto [x0, x1] = std::minmax_element(xs_all[c].begin(), xs_all[c].end());
      const auto [y0, y1] = std::minmax_element(ys_all[c].begin(), ys_all[c].end());
      lo[0] = std::min(lo[0], *x0), hi[0] = std::max(hi[0], *x1), lo[1] = std::min(lo[1], *y0), hi[1] = std::max(hi[1], *y1);
    }
    const double *xmin = &lo[0], *xmax = &hi[0], *ymin = &lo[1], *ymax = &hi[1];
    const std::string part = out + ".part.png";
    plsdev("pngcairo");
    plsfnam(part.c_str());
    plspage(0, 0, 900, 650, 0, 0);
    plscolbg(255, 255, 255);
    plscol0(15, 0, 0, 0);  // axes and labels in black on the white background
    plinit();
    plcol0(15);
    const double dx = (*xmax - *xmin) * 0.05 + 1e-300, dy = (*ymax - *ymin) * 0.05 + 1e-300;
    plenv(*xmin - dx, *xmax + dx, *ymin - dy, *ymax + dy, 0, 0);
    pllab(xlabel.c_str(), ylabel.c_str(), title.c_str());
    const PLINT colours[] = {9, 1, 3, 8, 12, 13};  // blue, red, green, brown, ...
    plwidth(2);
    size_t points = 0;
    for (size_t c = 0; c < xs_all.size(); ++c) {
      plcol0(colours[c % 6]);
      plline(static_cast<PLINT>(xs_all[c].size()), xs_all[c].data(), ys_all[c].data());
      points += xs_all[c].size();
    }
    if (!labels.empty()) {
      const PLINT n = static_cast<PLINT>(labels.size());
      std::vector<PLINT> opt(n, PL_LEGEND_LINE), tcol(n, 15), lcol(n), lsty(n, 1), zero(n, 0);
      std::vector<PLFLT> lwid(n, 2), fzero(n, 0);
      std::vector<const char*> text(n), sym(n, "");
      for (PLINT c = 0; c < n; ++c) lcol[c] = colours[c % 6], text[c] = labels[c].c_str();
      PLFLT w, h;
      plcol0(15);
      pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_LEFT | PL_POSITION_TOP, 0.02, 0.02,
               0.1, 0, 15, 1, 0, 0, n, opt.data(), 1.0, 1.0, 2.0, 1.0, tcol.data(), text.data(), zero.data(),
               zero.data(), fzero.data(), fzero.data(), lcol.data(), lsty.data(), lwid.data(), zero.data(),
               fzero.data(), zero.data(), sym.data());
    }
    plend();
    if (std::rename(part.c_str(), out.c_str()) != 0) throw std::runtime_error(out + ": cannot write");
    printf("fj_plot: %zu points -> %s\n", points, out.c_str());
  } catch (const std::exception& e) {
    fprintf(stderr, "fj_plot: %s\n", e.what());
    return 1;
  }
  return 0;
}
