#include "layout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fj {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Exact integrals over the annular sector r in [r1,r2], alpha in [a1,a2] (unit disc).
Element make_element(double r1, double r2, double a1, double a2) {
  Element e;
  const double da = a2 - a1;
  e.area = 0.5 * (r2 * r2 - r1 * r1) * da;
  const double m1 = (r2 * r2 * r2 - r1 * r1 * r1) / 3.0;  // int r^2 dr
  e.first_moment = Vec2(m1 * (std::sin(a2) - std::sin(a1)), m1 * (std::cos(a1) - std::cos(a2)));
  e.centroid = e.first_moment / e.area;
  e.inv_area = 1.0 / e.area;
  const double m3 = (std::pow(r2, 4) - std::pow(r1, 4)) / 4.0;  // int r^3 dr
  const double s2 = (std::sin(2 * a2) - std::sin(2 * a1)) / 4.0;
  e.ixx = m3 * (0.5 * da + s2);
  e.iyy = m3 * (0.5 * da - s2);
  e.ixy = m3 * 0.5 * (std::pow(std::sin(a2), 2) - std::pow(std::sin(a1), 2));
  return e;
}

}  // namespace

std::string Layout::check(int n_rings, int n_sectors) {
  if (n_rings < 1 || n_rings > kMaxRings)
    return "fj_nr " + std::to_string(n_rings) + ": allowed 1.." + std::to_string(kMaxRings);
  if (n_sectors < 1 || n_sectors > kMaxSectors)
    return "fj_nal " + std::to_string(n_sectors) + ": allowed 1.." + std::to_string(kMaxSectors);
  if (n_rings * n_sectors > kMaxElements)
    return "fj_nr x fj_nal = " + std::to_string(n_rings * n_sectors) + ": allowed at most " +
           std::to_string(kMaxElements) + " elements";
  return "";
}

Layout::Layout(int n_rings, int n_sectors) : n_r_(n_rings), n_alpha_(n_sectors) {
  if (n_rings < 1 || n_sectors < 1) throw std::invalid_argument(check(n_rings, n_sectors));
  const double da = 2.0 * kPi / n_sectors;
  for (int k = 0; k < n_rings; ++k)
    for (int j = 0; j < n_sectors; ++j)
      elements_.push_back(make_element(double(k) / n_rings, double(k + 1) / n_rings, j * da,
                                       (j + 1) * da));
  for (const Element& e : elements_) {
    area_ += e.area;
    first_ += e.first_moment;
    ixx_ += e.ixx;
    ixy_ += e.ixy;
    iyy_ += e.iyy;
    polar_ += e.area * e.centroid.squaredNorm();
    cmax_ = std::max(cmax_, e.centroid.norm());
  }
}

}  // namespace fj
