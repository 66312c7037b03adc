#include "plot.h"

#include <plplot/plplot.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace fj::post {

void plot_png(const std::string& out, const std::vector<Curve>& curves, const std::string& xlabel,
              const std::string& ylabel, const std::string& title) {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  bool any = false;
  for (const Curve& c : curves)
    for (size_t i = 0; i < c.x.size(); ++i) {
      lo[0] = std::min(lo[0], c.x[i]), hi[0] = std::max(hi[0], c.x[i]);
      lo[1] = std::min(lo[1], c.y[i]), hi[1] = std::max(hi[1], c.y[i]);
      any = true;
    }
  if (!any) throw std::runtime_error(out + ": nothing to plot");
  if (curves.front().shade) lo[1] = std::min(lo[1], 0.0);
  const std::string part = out + ".part.png";
  plsdev("pngcairo");
  plsfnam(part.c_str());
  plspage(0, 0, 900, 650, 0, 0);
  plscolbg(255, 255, 255);
  plscol0(15, 0, 0, 0);  // axes and labels in black on the white background
  plscol0(7, 200, 215, 240);  // light blue for shaded areas
  plinit();
  plcol0(15);
  const double dx = (hi[0] - lo[0]) * 0.05 + 1e-300, dy = (hi[1] - lo[1]) * 0.05 + 1e-300;
  plenv(lo[0] - dx, hi[0] + dx, lo[1] - dy, hi[1] + dy, 0, 0);
  pllab(xlabel.c_str(), ylabel.c_str(), title.c_str());
  const PLINT colours[] = {9, 1, 3, 8, 12, 13};
  plwidth(2);
  std::vector<std::string> labels;
  std::vector<PLINT> lcol;
  for (size_t c = 0; c < curves.size(); ++c) {
    const Curve& cv = curves[c];
    const PLINT n = static_cast<PLINT>(cv.x.size());
    if (cv.shade && n > 1) {
      std::vector<PLFLT> px(cv.x.begin(), cv.x.end()), py(cv.y.begin(), cv.y.end());
      px.push_back(cv.x.back()), py.push_back(0), px.push_back(cv.x.front()), py.push_back(0);
      plcol0(7);
      plfill(static_cast<PLINT>(px.size()), px.data(), py.data());
    }
    plcol0(colours[c % 6]);
    if (cv.points) plpoin(n, cv.x.data(), cv.y.data(), 17);
    else plline(n, cv.x.data(), cv.y.data());
    if (!cv.label.empty()) labels.push_back(cv.label), lcol.push_back(colours[c % 6]);
  }
  if (!labels.empty()) {
    const PLINT n = static_cast<PLINT>(labels.size());
    std::vector<PLINT> opt(n, PL_LEGEND_LINE), tcol(n, 15), lsty(n, 1), zero(n, 0);
    std::vector<PLFLT> lwid(n, 2), fzero(n, 0);
    std::vector<const char*> text(n), sym(n, "");
    for (PLINT c = 0; c < n; ++c) text[c] = labels[c].c_str();
    PLFLT w, h;
    plcol0(15);
    pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_RIGHT | PL_POSITION_TOP, 0.02, 0.02,
             0.1, 0, 15, 1, 0, 0, n, opt.data(), 1.0, 1.0, 2.0, 1.0, tcol.data(), text.data(), zero.data(),
             zero.data(), fzero.data(), fzero.data(), lcol.data(), lsty.data(), lwid.data(), zero.data(), fzero.data(),
             zero.data(), sym.data());
  }
  plend();
  if (std::rename(part.c_str(), out.c_str()) != 0) {
    std::remove(part.c_str());
    throw std::runtime_error(out + ": cannot write");
  }
}

}  // namespace fj::post
