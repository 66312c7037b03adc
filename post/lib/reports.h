// fjpost's analyses, one per kind of input (docs/fjpost.md; formulas in analysis.h and
// docs/formulas.md): a series table (tension, cyclic, wst, probe, thermal) or a dump (bonds of
// `compute flatjoint/local`, atoms) -> a Report and its files in an Outputs directory.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "analysis.h"
#include "crack_map.h"
#include "readers.h"
#include "report.h"

namespace fj::post {

struct PostOptions {
  std::vector<std::string> inputs;
  std::string out, kind, strain = "gauge", crack_axis = "z";
  std::string compute_id = "fjl";  // ID of compute flatjoint/local: dump columns c_<ID>[k]
  std::string title;               // in front of every plot title (the case and its load)
  bool json = false, no_png = false, have_plane = false;
  std::set<std::string> given;  // options given on the command line
  double tension_e = 0;         // E_ap of a tension series analysed in this run (for B)
  double lo = 0.1, hi = 0.5, plane = 0;
  double alpha_window = 50;     // dilatometry: alpha(T) from the rows within +-this [K]
  WstGeometry wst;
  std::string map_normal = "auto";  // crack map: the axis projected along (auto: the thinnest)
  WstOutline outline;               // WST groove and notch for the crack map (--wst-outline or the series)
  double weibull_m = 0, weibull_sigma0 = 0;  // the law the strengths are tested against (0: fitted)
  int bins = 30;                    // strength histogram bins
};

// Frames at most in a bond dump's crack_growth.pvd (the distinct first-failure steps, evenly thinned).
inline constexpr size_t kGrowthFrames = 50;

Report tension(const Series& s, PostOptions& o, Outputs& out);
Report cyclic(const Series& s, const PostOptions& o, Outputs& out);
Report wst(const Series& s, const PostOptions& o, Outputs& out);
Report probe(const Series& s, Outputs& out);
Report thermal(const Series& s, const PostOptions& o, Outputs& out);
Report bonds(const std::string& path, const PostOptions& o, Outputs& out);
Report atoms(const std::string& path, const PostOptions& o, Outputs& out);
Report shock(const Series& s, const PostOptions& o, Outputs& out);
Report retained(const Series& s, const PostOptions& o, Outputs& out);

// One input, by what it is (sniff): a dump of bonds or atoms, or a series of its kind.
Report analyse(const std::string& in, PostOptions& o, Outputs& out);

// Every input of o, tension series first, then the other series, then dumps (their E_ap serves a WST series of the same run); a bond
// dump X.dump brings its series X_series.txt along (each such pairing passed to `say`). Inputs
// inside the output directory are refused.
std::vector<Report> analyse_inputs(PostOptions& o, Outputs& out, const std::function<void(const std::string&)>& say);

}  // namespace fj::post
