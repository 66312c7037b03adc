// fj_plot: x-y curves from a whitespace- or comma-separated table into a PNG (PLplot, pngcairo
// driver; no display needed). Lines starting with # are skipped.
//
//   fj_plot TABLE OUT.png --x 2 --y 3 [--xlabel ...] [--ylabel ...] [--title ...]
//           [--xscale 1] [--yscale 1]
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
  CLI11_PARSE(app, argc, argv);
  try {
    if (out == table) throw std::runtime_error(out + ": would overwrite the input");
    std::ifstream in(table);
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
        throw std::runtime_error(table + ":" + std::to_string(ln) + ": fewer than " + std::to_string(std::max(cx, cy)) +
                                 " numbers");
      x.push_back(v[cx - 1] * xs);
      y.push_back(v[cy - 1] * ys);
    }
    if (x.size() < 2) throw std::runtime_error(table + ": fewer than 2 data lines");
    const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
    const auto [ymin, ymax] = std::minmax_element(y.begin(), y.end());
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
    plcol0(9);
    plwidth(2);
    plline(static_cast<PLINT>(x.size()), x.data(), y.data());
    plend();
    if (std::rename(part.c_str(), out.c_str()) != 0) throw std::runtime_error(out + ": cannot write");
    printf("fj_plot: %zu points -> %s\n", x.size(), out.c_str());
  } catch (const std::exception& e) {
    fprintf(stderr, "fj_plot: %s\n", e.what());
    return 1;
  }
  return 0;
}
