// fjcalibrate: finds local flat-joint parameters for target apparent properties by running the
// project's decks (periodic-cell probes: examples/homogenisation/in.probe; uniaxial tension:
// examples/tension/in.tension). Parses and checks the options, then dispatches to post/lib
// (calibrate.h: the searches; calibrate_run.h: the simulations, their log and the result table);
// docs/fjcalibrate.md.
//
// Every finished simulation is appended to WORK/calibration.log (parameters, results, run time);
// a rerun of the same command replays the searches from the log and runs only what is missing.
// One run per WORK at a time (calibrate_lock.h): a second one exits 4 at once.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "calibrate.h"
#include "calibrate_lock.h"
#include "calibrate_plot.h"
#include "calibrate_run.h"
#include "cli.h"
#include "output.h"

namespace fs = std::filesystem;
using namespace fj::post;

namespace {

constexpr int kWorkBusy = 4;  // exit status: another fjcalibrate holds --work (docs/fjcalibrate.md)

struct Options {
  RunSetup run;
  Targets targets;
  LocalParams start;
  Limits limits;
  std::string elastic, start_m = "inf", probes;  // probes: "" = static, dynamic with --match-gap
};

// "inf" or a finite number > 0: the Weibull modulus to start from.
CLI::Validator weibull_modulus() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool ok = text == "inf" || (!text.empty() && *end == '\0' && std::isfinite(v) && v > 0);
        return ok ? std::string() : text + ": allowed (0, inf] (a number > 0, or inf: a uniform strength)";
      },
      "> 0 or inf");
}

void add_options(CLI::App& app, Options& o) {
  using cli::finite;
  constexpr double inf = std::numeric_limits<double>::infinity();
  const auto positive = finite(0, inf, true, true);
  const auto pascal = finite(0, inf, true, true, "Pa");
  const int most = std::numeric_limits<int>::max();
  RunSetup& s = o.run;
  Targets& tg = o.targets;
  app.add_option("--work", s.work, "directory for the simulation log, the simulations and the result (reused to resume)")->required();
  app.add_option("--cell", s.cell, "periodic cell (fj_pack --periodic xyz) for E and nu by probes")->check(CLI::ExistingFile);
  app.add_option("--specimen", s.specimen, "tension specimen (examples/common/make_specimen.sh) for strength, E_s / E_ap")
      ->check(CLI::ExistingFile);
  app.add_option("--E", tg.E.value, "target Young's modulus [Pa]")->check(pascal);
  app.add_option("--nu", tg.nu.value, "target Poisson's ratio (periodic cell)")->check(finite(-1, 0.5, true, true));
  app.add_option("--strength", tg.strength.value, "target apparent tensile strength [Pa]")->check(pascal);
  app.add_option("--es-ratio", tg.es_ratio.value, "target E_s / E_ap (non-linearity; Weibull m)")->check(finite(0, 1, true));
  app.add_option("--gf", tg.gf.value, "target fracture energy G_f of the wedge splitting test [J/m^2] (softening elements' G_I)")
      ->check(finite(0, 1e7, true, true, "J/m^2"));
  app.add_option("--wst-specimen", s.wst_specimens,
                 "WST prism(s) (examples/wst/make_wst_specimen.sh) for --gf; several (other packings): G_f is their mean")
      ->check(CLI::ExistingFile);
  app.add_option("--tol-gf", tg.gf.tol, "relative tolerance on G_f")->default_val(0.05)->check(positive);
  app.add_option("--tol-E", tg.E.tol, "relative tolerance on E")->default_val(0.01)->check(positive);
  app.add_option("--tol-nu", tg.nu.tol, "absolute tolerance on nu")->default_val(0.005)->check(positive);
  app.add_option("--tol-strength", tg.strength.tol, "relative tolerance on the strength")->default_val(0.02)->check(positive);
  app.add_option("--tol-es", tg.es_ratio.tol, "absolute tolerance on E_s / E_ap")->default_val(0.02)->check(positive);
  app.add_option("--elastic", o.elastic, "where E is measured: probe (periodic cell) or tension [probe with --cell]")
      ->check(cli::one_of({"probe", "tension"}));
  app.add_option("--probes", o.probes, "periodic-cell E and nu: static (flatjoint/stiffness, exact, seconds) or dynamic (relaxed probes) [static; dynamic with --match-gap]")
      ->check(cli::one_of({"static", "dynamic"}));
  app.add_flag("--match-gap", tg.match_gap, "first raise the gap until compression and tension probes agree");
  app.add_option("--gap-tol", tg.gap_tol, "accepted |E_c / E_t - 1|")->capture_default_str()->check(positive);
  app.add_option("--gap", o.start.gap, "installation gap to start from [m]")->capture_default_str()->check(finite(0, inf, true, true, "m"));
  app.add_option("--start-E", o.start.E, "E* to start from [Pa]")->capture_default_str()->check(pascal);
  app.add_option("--start-K", o.start.K, "K* to start from")->capture_default_str()->check(positive);
  app.add_option("--start-sigma0", o.start.sigma0, "local tensile strength / Weibull scale to start from [Pa]")
      ->capture_default_str()->check(pascal);
  app.add_option("--start-gI", o.start.gI, "softening elements' mode I fracture energy G_I to start from (kept without --gf) [J/m^2] [0: brittle; --gf G: G / 3]")
      ->check(finite(0, 1e7, false, true, "J/m^2"));
  app.add_option("--gII-ratio", s.gII_ratio, "mode II fracture energy over G_I of the softening elements")
      ->capture_default_str()->check(finite(0, 1e4, true, true));
  app.add_option("--tension-stop", s.tension_stop, "the tension test stops when the stress has fallen below this x its peak")
      ->capture_default_str()->check(finite(0, 1, true, true));
  app.add_option("--wst-rate", s.wst_rate, "WST load-line opening rate [m/s]")->capture_default_str()->check(finite(0, 1, true, false, "m/s"));
  app.add_option("--wst-maxopen", s.wst_maxopen, "WST opening limit: reached before the G_f cut-off, the simulation fails [m]")
      ->capture_default_str()->check(finite(0, 0.01, true, false, "m"));
  app.add_option("--start-m", o.start_m, "Weibull modulus to start from (inf = uniform)")->capture_default_str()->check(weibull_modulus());
  app.add_option("--cohesion", s.cohesion, "local cohesion c, kept [Pa]")->capture_default_str()->check(finite(0, inf, false, true, "Pa"));
  app.add_option("--erate", s.erate, "tension strain rate [1/s]")->capture_default_str()->check(finite(0, inf, true, true, "1/s"));
  app.add_option("--seed", s.seed, "Weibull seed")->capture_default_str();
  app.add_option("--K-max", o.limits.K_hi, "largest K* searched")->capture_default_str()->check(finite(o.limits.K_lo, inf, true, true));
  app.add_option("--m-min", o.limits.m_lo, "smallest Weibull modulus searched")->capture_default_str()->check(finite(1, inf, false, true));
  app.add_option("--np", s.np, "MPI ranks per simulation")->capture_default_str()->check(cli::whole(1, most));
  app.add_option("--checkpoint", s.checkpoint,
                 "steps between checkpoints of the tension and WST simulations: one stopped with fjcalibrate continues "
                 "from its last checkpoint when fjcalibrate is run again (0: none)")
      ->capture_default_str()->check(cli::whole(0, 1000000000));
  app.add_option("--jobs", s.jobs, "simulations side by side [cores / np]")->check(cli::whole(1, most));
  app.add_option("--max-simulations", s.max_new, "stop after this many new simulations (resume by rerunning)")
      ->check(cli::whole(0, most));
  app.add_option("--progress", s.progress_every, "seconds between progress lines of the running simulations (0: none)")
      ->capture_default_str()->check(finite(0, 86400, false, false, "s"));
  app.add_option("--decks", s.decks, "source tree with examples/ (the decks)")->capture_default_str()->check(CLI::ExistingDirectory);
}

// What the options say together (each alone is checked by its validator); false after naming
// every problem on stderr.
bool consistent(const Options& o) {
  const RunSetup& s = o.run;
  const Targets& tg = o.targets;
  bool ok = true;
  const auto refuse = [&](const std::string& why) { std::fprintf(stderr, "fjcalibrate: %s\n", why.c_str()), ok = false; };
  if (!tg.E.set && !tg.nu.set && !tg.strength.set && !tg.es_ratio.set && !tg.gf.set && !tg.match_gap)
    refuse("no target: give --E, --nu, --strength, --es-ratio, --gf or --match-gap");
  if (tg.gf.set && s.wst_specimens.empty()) refuse("--gf needs --wst-specimen (a WST prism: examples/wst/make_wst_specimen.sh)");
  if (tg.gf.set && !(o.start.gI > 0)) refuse("--start-gI 0 with --gf: a fracture energy target needs softening elements (G_I > 0)");
  if (!tg.gf.set && !s.wst_specimens.empty()) refuse("--wst-specimen is used by --gf only: give --gf or leave it out");
  for (size_t i = 0; i < s.wst_specimens.size(); ++i)
    for (size_t k = 0; k < i; ++k)
      if (file_hash(s.wst_specimens[i]) == file_hash(s.wst_specimens[k]))
        refuse("--wst-specimen: " + s.wst_specimens[k] + " and " + s.wst_specimens[i] +
               " are the same prism (equal content): give each packing once");
  if (o.start.gI > 0 && !(tg.strength.set || tg.es_ratio.set || tg.gf.set || (tg.E.set && tg.elastic == Test::tension)))
    refuse("--start-gI " + number_text(o.start.gI) + ": softening elements act in the tension and WST tests only; "
           "give --strength, --es-ratio, --gf or --E with --elastic tension");
  if ((tg.nu.set || tg.match_gap || (tg.E.set && tg.elastic == Test::probe)) && s.cell.empty())
    refuse("--nu, --match-gap and --E with --elastic probe need --cell (a periodic cell)");
  if ((tg.strength.set || tg.es_ratio.set || (tg.E.set && tg.elastic == Test::tension)) && s.specimen.empty())
    refuse("--strength, --es-ratio and --E with --elastic tension need --specimen (a tension specimen)");
  if (!(o.start.K >= o.limits.K_lo && o.start.K <= o.limits.K_hi))
    refuse("--start-K " + number_text(o.start.K) + ": allowed [" + number_text(o.limits.K_lo) + ", " +
           number_text(o.limits.K_hi) + "] (--K-max)");
  if (tg.nu.set && tg.elastic == Test::tension)
    refuse("--nu with --elastic tension: the tension deck measures no lateral strain; use --elastic probe with --cell");
  if (o.probes == "static" && tg.match_gap)
    refuse("--match-gap with --probes static: the static solve is linear, its compression and tension moduli agree "
           "by construction; match the gap with --probes dynamic");
  if (const std::string why = work_folder_problem(s.work); !why.empty()) refuse(why);
  for (const char* d : {"/examples/homogenisation/in.probe", "/examples/tension/in.tension", "/examples/common/specimen.in",
                        "/examples/wst/in.wst"})
    if (!fs::is_regular_file(s.decks + d)) refuse("--decks " + s.decks + ": no " + d);
  return ok;
}

// Targets set by the options given, defaults that depend on others, absolute paths.
void complete(const CLI::App& app, Options& o) {
  Targets& tg = o.targets;
  RunSetup& s = o.run;
  tg.E.set = app.count("--E") > 0, tg.nu.set = app.count("--nu") > 0;
  tg.strength.set = app.count("--strength") > 0, tg.es_ratio.set = app.count("--es-ratio") > 0;
  tg.gf.set = app.count("--gf") > 0;
  tg.wst_packings = std::max<int>(1, static_cast<int>(s.wst_specimens.size()));
  tg.nu.relative = tg.es_ratio.relative = false;
  if (tg.gf.set && !app.count("--start-gI")) o.start.gI = tg.gf.value / 3;  // the WST's G_f is ~3 G_I (docs/fjcalibrate.md)
  s.softening = o.start.gI > 0;
  if (!app.count("--jobs")) s.jobs = std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)) / std::max(1, s.np));
  o.start.m = o.start_m == "inf" ? kInf : std::strtod(o.start_m.c_str(), nullptr);
  if (o.elastic.empty()) o.elastic = s.cell.empty() ? "tension" : "probe";
  tg.elastic = o.elastic == "probe" ? Test::probe : Test::tension;
  // the gap stage compares compression and tension probes, which only the dynamic (non-linear)
  // probes tell apart; E and nu alone: the static solve, the same answer to 1e-5 in seconds
  if (o.probes.empty()) o.probes = tg.match_gap ? "dynamic" : "static";
  s.static_probes = o.probes == "static" && !s.cell.empty();  // no cell: no probes (the setup text unchanged)
}

// The calibration: simulations (from the log where it can), calibration.md, the table on stdout.
int calibrate_and_report(const Options& o) {
  const RunSetup& s = o.run;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    fs::create_directories(s.work);
    const WorkLock lock(s.work);  // held to the end: a second run on this folder refuses (exit 4)
    fs::remove(s.work + "/calibration.md");  // a result of an earlier run must not look current
    fs::remove(s.work + "/calibration.png");
    Simulations sims(s, setup_text(s));
    std::printf("fjcalibrate: %zu simulations in the log %s/calibration.log\n", sims.logged(), s.work.c_str());
    History history;  // every simulation asked, in order: the achieved-vs-target curve
    const auto record = [&](const std::vector<Job>& j) {
      const std::vector<Measured> r = sims(j);
      for (size_t k = 0; k < j.size(); ++k) history.push_back({j[k], r[k]});
      return r;
    };
    const Calibration cal = calibrate(o.targets, o.start, record, o.limits);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string t = calibration_table(o.targets, cal, sims, wall, s);
    const std::string out = s.work + "/calibration.md";
    write_file(out, t);
    std::printf("\n%s\nfjcalibrate: wrote %s\n", t.c_str(), out.c_str());
    const std::vector<TargetTrace> traces = target_traces(o.targets, history);
    if (!traces.empty()) {
      calibration_png(s.work + "/calibration.png", traces);
      std::printf("fjcalibrate: wrote %s/calibration.png (achieved / target per simulation)\n", s.work.c_str());
    }
    return finish("fjcalibrate", cal.all_reached ? 0 : 1);
  } catch (const WorkBusy& e) {
    std::fprintf(stderr, "fjcalibrate: %s\n", e.what());
    return kWorkBusy;
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "fjcalibrate: %s; rerun the same command to resume from %s/calibration.log\n", e.what(), s.work.c_str());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fjcalibrate: %s; finished simulations are kept in %s/calibration.log\n", e.what(), s.work.c_str());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ignore_file_size_signal();
  forward_signals_to_simulations();
  CLI::App app{"fjcalibrate: local flat-joint parameters for target apparent properties (seed Fig. 4, section 4.2)"};
  Options o;
  o.run.decks = FJ_SOURCE_DIR;
  add_options(app, o);
  if (const int status = cli::parse(app, argc, argv, "fjcalibrate"); status >= 0) return status;
  complete(app, o);
  if (!consistent(o)) return cli::kBadOption;
  RunSetup& s = o.run;
  if (!s.cell.empty()) s.cell = fs::absolute(s.cell).string();
  if (!s.specimen.empty()) s.specimen = fs::absolute(s.specimen).string();
  for (std::string& f : s.wst_specimens) f = fs::absolute(f).string();
  s.work = fs::absolute(s.work).string();
  s.liggghts = (fs::path(fs::canonical("/proc/self/exe")).parent_path() / "liggghts-fj").string();
  if (!fs::is_regular_file(s.liggghts)) {
    std::fprintf(stderr, "fjcalibrate: %s not found next to fjcalibrate\n", s.liggghts.c_str());
    return 2;
  }
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0), setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  setenv("OMPI_MCA_rmaps_base_oversubscribe", "1", 0);
  setenv("OMPI_MCA_hwloc_base_binding_policy", "none", 0);  // side-by-side runs must not share core 0

  return calibrate_and_report(o);
}
