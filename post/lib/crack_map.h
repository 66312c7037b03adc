// The crack map: failed bonds of a bond dump projected on the specimen's mid-plane, coloured by
// failure mode (tension, shear, mixed; damaged-but-not-broken bonds lighter), with the specimen's
// outline and, for the WST, the groove and the starter notch (the seed's Fig. 15 look); a PNG
// through post/lib/plot.h (whole or absent). docs/fjpost.md, "crack map".
#pragma once

#include <array>
#include <string>
#include <vector>

#include "analysis.h"

namespace fj::post {

enum class FailureMode { tension = 0, shear = 1, mixed = 2 };
const char* mode_name(FailureMode m);
// Tension: only tensile element failures; shear: only shear ones; mixed: both.
FailureMode failure_mode(int failed_tension, int failed_shear);

// Axis of least extent of the bonds' centres (0 x, 1 y, 2 z; a tie goes to the lower axis): the
// through-thickness axis, the normal of the mid-plane the map is drawn on.
int thinnest_axis(const std::vector<BondRow>& bonds);
// The in-plane axes (u, v) of the map for a normal axis, in increasing order: x -> (y, z),
// y -> (x, z), z -> (x, y).
std::array<int, 2> map_axes(int normal);

// The WST's groove and notch in the map plane (x across the crack, y up) [m]: the groove of
// width groove_width from the top down to groove_bottom, the notch of width notch_width from
// there down to notch_tip, both centred on x = centre.
struct WstOutline {
  bool set = false;
  double centre = 0, top = 0, groove_width = 0, groove_bottom = 0, notch_width = 0, notch_tip = 0;
};
// The outline as a closed polyline (u, v) [m]: top edge left of the groove, down the groove and
// notch and back up.
std::vector<std::array<double, 2>> wst_cut_polyline(const WstOutline& w);

// One drawn bond: its map position [m], the PNG pixel (column, row from the top left) of its
// marker's centre, mode and whether broken (state 2) or damaged (state 1).
struct MapPoint {
  double u = 0, v = 0;
  int column = 0, row = 0;
  FailureMode mode = FailureMode::tension;
  bool broken = false;
  bool softening = false;  // no element separated, some softening: partly open, drawn apart
};

// The map's geometry: the frame (bond extent, padded), the page and the viewport with equal scales
// on both axes, and the pixel of a map position in the PNG.
struct MapFrame {
  int normal = 2;
  std::array<int, 2> axes{0, 1};
  double u0 = 0, u1 = 1, v0 = 0, v1 = 1;              // window [m]
  double bu0 = 0, bu1 = 1, bv0 = 0, bv1 = 1;          // the bond centres' extent (the specimen outline) [m]
  double vx0 = 0, vx1 = 1, vy0 = 0, vy1 = 1;          // viewport, normalised page coordinates
  static constexpr int kWidth = 900, kHeight = 650;   // page [pixels]
  std::array<int, 2> pixel(double u, double v) const; // (column, row)
};
MapFrame map_frame(const std::vector<BondRow>& bonds, int normal);

struct CrackMap {
  MapFrame frame;
  std::vector<MapPoint> points;  // softening first, then damaged, then broken (drawing order)
  long count[2][3] = {};         // [broken][mode] of the bonds with a separated element
  long softening = 0;            // bonds whose damaged elements all soften (none separated yet)
};
// The damaged bonds (state >= 1) of `bonds` projected along `normal`: those with a separated element by
// mode and state, those with softening elements only apart.
CrackMap crack_map(const std::vector<BondRow>& bonds, int normal);

// The PNG: the specimen outline (the bond centres' extent, grey), the WST cut when given, the points by mode and state,
// a legend with the counts; `title` on top.
void crack_map_png(const std::string& out, const CrackMap& map, const WstOutline& wst, const std::string& title);

}  // namespace fj::post
