// fjpost: LIGGGHTS series tables and bond dumps -> moduli, strength, damage, fracture energy,
// brittleness, crack measures; a table on stdout (or --json), CSV of every curve, PNG plots, VTK.
// Parses the options and dispatches to post/lib (reports.h, report.h); docs/fjpost.md.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "cli.h"
#include "output.h"
#include "text.h"
#include "report.h"
#include "reports.h"

using namespace fj::post;

namespace {

void add_options(CLI::App& app, PostOptions& o, std::vector<double>& outline) {
  using cli::finite;
  app.add_option("inputs", o.inputs, "series tables (fix print) and bond dumps (dump local)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", o.out, "output directory (default: <first input>.fjpost); must be new or made by fjpost");
  app.add_option("--kind", o.kind, "override what the series is")->check(CLI::IsMember({"tension", "cyclic", "wst", "probe", "thermal", "shock", "retained"}));
  app.add_flag("--json", o.json, "print JSON instead of the table");
  app.add_flag("--no-png", o.no_png, "skip the plots");
  app.add_option("--title", o.title, "in front of every plot title: the case and its load (e.g. 'm = 3, dT = 40 K')")
      ->check(cli::text_line(80));
  app.add_option("--strain", o.strain, "strain measure: gauge (extensometer) or grip")->check(CLI::IsMember({"gauge", "grip"}))->capture_default_str();
  app.add_option("--window-lo", o.lo, "E_ap window: lowest stress over the peak")->check(finite(0, 1))->capture_default_str();
  app.add_option("--window-hi", o.hi, "E_ap window: highest stress over the peak")->check(finite(0, 1))->capture_default_str();
  app.add_option("--wedge-angle", o.wst.wedge_angle_deg, "WST wedge angle [deg]")->check(finite(0.1, 179, false, false, "deg"))->capture_default_str();
  app.add_option("--wedge-friction", o.wst.wedge_friction, "WST friction coefficient at the wedge")->check(finite(0, 1))->capture_default_str();
  app.add_option("--ligament-width", o.wst.ligament_width, "WST ligament width b [m]")->check(finite(0, 1e3, true, false, "m"));
  app.add_option("--ligament-height", o.wst.ligament_height, "WST ligament height h [m]")->check(finite(0, 1e3, true, false, "m"));
  app.add_option("--lever", o.wst.lever, "WST lever y of F_H to the ligament centroid [m]")->check(finite(0, 1e3, false, false, "m"));
  app.add_option("--E", o.wst.youngs_modulus, "Young's modulus for l_ch and B [Pa]")->check(finite(0, 1e15, true, false, "Pa"));
  app.add_option("--cutoff", o.wst.cutoff, "G_f cut-off: fraction of F_max after the peak")->check(finite(0, 1))->capture_default_str();
  app.add_option("--alpha-window", o.alpha_window, "dilatometry: alpha(T) from the rows within +- this [K]")
      ->check(finite(0, 1e4, true, false, "K"))->capture_default_str();
  app.add_option("--crack-axis", o.crack_axis, "axis normal to the crack plane")->check(CLI::IsMember({"x", "y", "z"}))->capture_default_str();
  app.add_option("--crack-plane", o.plane, "crack plane position along the axis [m] (default: median of the failed bonds)")
      ->check(finite(-1e30, 1e30, false, false, "m"));
  app.add_option("--map-normal", o.map_normal, "crack map: axis projected along (auto: the thinnest axis of the bonds' extent)")
      ->check(CLI::IsMember({"auto", "x", "y", "z"}))->capture_default_str();
  app.add_option("--wst-outline", outline, "crack map: WST groove and notch CENTRE,TOP,GROOVE_W,GROOVE_BOTTOM,NOTCH_W,NOTCH_TIP [m]")
      ->delimiter(',')->expected(6)->check(finite(-1e3, 1e3, false, false, "m"));
  app.add_option("--weibull-m", o.weibull_m, "strength histogram: Weibull modulus of the law tested (default: fitted)")
      ->check(finite(0, 1e3, true, false));
  app.add_option("--weibull-sigma0", o.weibull_sigma0, "strength histogram: Weibull scale of the law tested [Pa]")
      ->check(finite(0, 1e12, true, false, "Pa"));
  app.add_option("--bins", o.bins, "strength histogram: bins")->check(cli::whole(1, 10000))->capture_default_str();
  app.add_option("--compute-id", o.compute_id, "ID of the compute flatjoint/local of a bond dump (columns c_ID[k])")
      ->check(cli::identifier())->capture_default_str();
}

// The options that must agree with one another (each alone is checked by its validator): a
// message naming them, the values and what is allowed, or "".
std::string inconsistent(const PostOptions& o, const std::vector<double>& outline) {
  if (o.lo >= o.hi) return "--window-lo " + number_text(o.lo) + " must be below --window-hi " + number_text(o.hi);
  if ((o.weibull_m > 0) != (o.weibull_sigma0 > 0))
    return "--weibull-m and --weibull-sigma0: give both (the law tested) or neither (the fitted law)";
  if (outline.empty()) return "";
  const double gw = outline[2], gb = outline[3], nw = outline[4], nt = outline[5], top = outline[1];
  if (!(gw > 0 && nw > 0 && nw <= gw && nt < gb && gb < top))
    return "--wst-outline " + number_text(outline[0]) + "," + number_text(top) + "," + number_text(gw) + "," + number_text(gb) +
           "," + number_text(nw) + "," + number_text(nt) +
           ": allowed 0 < NOTCH_W <= GROOVE_W and NOTCH_TIP < GROOVE_BOTTOM < TOP [m]";
  return "";
}

// The table (or JSON) of every input, after the pairings of dumps with their series.
void run(PostOptions& o, Outputs& out) {
  const auto say = [](const std::string& line) { std::printf("fjpost: %s\n", line.c_str()); };
  const std::vector<Report> reps = analyse_inputs(o, out, say);
  const std::string text = o.json ? json_text(reps, out.written) : table_text(reps, out.written);
  std::fputs(text.c_str(), stdout);
}

}  // namespace

int main(int argc, char** argv) {
  ignore_file_size_signal();
  CLI::App app{"fjpost: LIGGGHTS series and bond dumps of the liggghts-fj decks -> moduli, strength, damage, G_f, B, cracks"};
  PostOptions o;
  std::vector<double> outline;
  add_options(app, o, outline);
  if (const int status = cli::parse(app, argc, argv, "fjpost"); status >= 0) return status;
  o.have_plane = app.count("--crack-plane") > 0;
  for (const CLI::Option* opt : app.get_options())
    if (opt->count() > 0) o.given.insert(opt->get_name());
  if (const std::string why = inconsistent(o, outline); !why.empty()) {
    std::fprintf(stderr, "fjpost: %s\n", why.c_str());
    return cli::kBadOption;
  }
  if (!outline.empty())
    o.outline = {true, outline[0], outline[1], outline[2], outline[3], outline[4], outline[5]};
  std::vector<std::string> written;
  try {
    Outputs out(o.out.empty() ? o.inputs.front() + ".fjpost" : o.out, written);
    out.title_prefix = o.title;
    run(o, out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fjpost: %s\n", e.what());
    for (const auto& f : written) std::fprintf(stderr, "fjpost: written whole before the error: %s\n", f.c_str());
    return 1;
  }
  return finish("fjpost", 0);
}
