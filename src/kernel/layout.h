// Element layout of the flat-joint interface disc (plain C++, Eigen only).
//
// N_r rings of equal width x N_alpha sectors (Potyondy 2012, ARMA 12-501; seed D3.1 Fig. 1),
// stored for a disc of unit radius and scaled by R_b for each bond (area R^2, first moment
// R^3, second moment R^4).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <string>
#include <vector>

namespace fj {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

struct Element {
  double area;        // element area on the unit disc
  Vec2 first_moment;  // integral of rho dA over the element (= area * centroid)
  Vec2 centroid;      // element centroid in the interface frame
  double ixx, ixy, iyy;  // integral of rho rho^T dA, about the disc centre
  double inv_area;    // 1 / area (softening elements' stresses, without a division per step)
};

#ifndef FJ_MAX_ELEMENTS
#define FJ_MAX_ELEMENTS 32  // the bit masks hold 32; a bond stores only its layout's elements
#endif

class Layout {
public:
  // Most elements per bond: the failure masks hold 32 bits. A bond stores shear forces for its
  // layout's elements only, and only once one has failed (bond_store.h), so the cap costs nothing.
  static constexpr int kMaxElements = FJ_MAX_ELEMENTS;
  static_assert(kMaxElements >= 1 && kMaxElements <= 32, "FJ_MAX_ELEMENTS must be in 1..32 (bit masks)");
  static constexpr int kMaxRings = 8;
  static constexpr int kMaxSectors = 32;

  Layout() = default;
  // Any counts >= 1 (throws std::invalid_argument otherwise), so that refinement studies can
  // go beyond a bond's history; the bond functions need fits_history() (see check()).
  Layout(int n_rings, int n_sectors);
  bool fits_history() const { return size() >= 1 && size() <= kMaxElements; }

  int rings() const { return n_r_; }
  int sectors() const { return n_alpha_; }
  int size() const { return static_cast<int>(elements_.size()); }
  const Element& operator[](int e) const { return elements_[e]; }

  // Lumped polar moment sum_e A_e |c_e|^2 on the unit disc: the layout's own
  // twisting stiffness factor (M_t = k_s R_b^4 * this * theta_t), -> pi/2 when refined.
  double lumped_polar_moment() const { return polar_; }

  // Sums over all elements on the unit disc (closed-form evaluation of intact bonds).
  double area() const { return area_; }
  const Vec2& first_moment() const { return first_; }
  double ixx() const { return ixx_; }
  double ixy() const { return ixy_; }
  double iyy() const { return iyy_; }
  double max_centroid_radius() const { return cmax_; }

  // "" when (n_rings, n_sectors) fits a bond's history, else a sentence naming the limit.
  static std::string check(int n_rings, int n_sectors);

private:
  int n_r_ = 0, n_alpha_ = 0;
  std::vector<Element> elements_;
  double area_ = 0, ixx_ = 0, ixy_ = 0, iyy_ = 0, polar_ = 0, cmax_ = 0;
  Vec2 first_ = Vec2::Zero();
};

}  // namespace fj
