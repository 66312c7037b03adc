// fjcalibrate's simulations (docs/fjcalibrate.md): each job of calibrate.h run as one LIGGGHTS
// deck in its own directory and process group, its result read with post/lib's readers and
// analyses, and appended to the simulation log, from which a rerun answers what already ran.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibrate.h"
#include "calibrate_process.h"

namespace fj::post {

// in.tension's own stop fraction: a setup with it passes no `-var stop` and names none in the log
constexpr double kTensionStopDeck = 0.3;

// What every simulation of one calibration shares (the files, rates and decks it runs with).
struct RunSetup {
  std::string cell, specimen, work, decks, liggghts;  // decks: a source tree with examples/
  // WST prisms (examples/wst/make_wst_specimen.sh) for G_f, one per packing (none: no WST); a
  // WST job runs on wst_specimens[job.packing]
  std::vector<std::string> wst_specimens;
  int np = 1, jobs = 1, max_new = -1;                 // MPI ranks, side-by-side runs, new runs allowed (-1: any)
  double erate = 0.1, cohesion = 30e6, probe_strain = 1e-5;
  double progress_every = 30;  // seconds between progress lines of running simulations (0: none)
  bool static_probes = false;  // E and nu of the cell by flatjoint/stiffness (exact, linear) instead of dynamic probes
  long seed = 15485863;
  // softening elements (jobs with G_I > 0): G_II = gII_ratio G_I; the WST's opening rate and the
  // opening at which it stops if F_H has not fallen to the G_f cut-off (an error: G_f a bound)
  bool softening = false;  // some job may have G_I > 0 (the setup line then names these)
  double gII_ratio = 5, wst_rate = 0.005, wst_maxopen = 1e-4;
  double tension_stop = kTensionStopDeck;  // the tension test stops when the stress falls below this x its peak (in.tension stop)
  // steps between checkpoints of the tension and WST decks (-var checkpoint; 0: none): a simulation
  // stopped with fjcalibrate continues from its last checkpoint when fjcalibrate is run again
  long checkpoint = 0;
};

// Thrown when --max-simulations stops the run (a rerun resumes from the log).
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* test_name(Test t);

// FNV-1a of a file's bytes as 16 hex digits ("-" for no file): the log's setup names files by content.
std::string file_hash(const std::string& path);

// The log's setup: what the results depend on besides a job's parameters (files, rates, decks).
std::string setup_text(const RunSetup& s);

// The simulation log: a `# setup` line, then one line per finished simulation, `key | results`
// (calibrate.h: log_line).
class SimulationLog {
 public:
  // Replays PATH when it exists; a log written for another setup (or not a log) is refused
  // rather than answered from; a line that is not whole is named with file:line on stderr and
  // its simulation runs again.
  SimulationLog(const std::string& path, const std::string& setup);
  static std::string key(const Job& j);  // "tension gap .. E .. K .. sigma0 .. m .."
  const Measured* find(const std::string& k) const;
  void add(const std::string& k, const Measured& m);  // appended and flushed; throws when it cannot
  size_t size() const { return done_.size(); }

 private:
  void read(const std::string& setup);
  std::string path_;
  std::map<std::string, Measured> done_;
};

// The shell command that runs one job in `dir` (mpirun, liggghts-fj, the deck and its -var);
// `resume`: the same with -var resume 1 (continue from the checkpoint that dir/checkpoint.in
// names), its screen appended to the one before.
std::string simulation_command(const RunSetup& s, const Job& j, const std::string& dir, bool resume = false);

// The line a finished deck prints last (in.tension "TENSION: done", in.wst "WST: done"; "" for
// the probes): a simulation counts as finished only when its screen, after the segments before a stop, holds it.
const char* done_line(Test t);

// The result of a finished job from the series its deck wrote in `dir` (ok = false with the reason).
Measured read_result(const Job& j, const std::string& dir);

// A progress line of a running simulation from what its deck has written so far in `dir`, after
// `seconds`: for the tension test the grip strain as a percent of the deck's limit (in.tension
// maxstrain, 1e-3), the stress and its peak, and the time left at most (the grip strain grows
// linearly in time; the run stops earlier, after the peak); for the probes the rows written.
// "" when nothing is written yet (or the file is being written: a torn read is skipped).
std::string progress_text(const Job& j, const std::string& dir, double seconds);

// Runs jobs as an Evaluator of calibrate.h: answered from the log where it can, the rest in
// batches of `jobs` side by side, each in WORK/sims/NNNN (job.txt, screen, the deck's files).
class Simulations {
 public:
  using Command = std::function<std::string(const Job&, const std::string& dir, bool resume)>;
  // `command` defaults to simulation_command(s, ...); the log is WORK/calibration.log.
  Simulations(const RunSetup& s, const std::string& setup, Command command = {});
  std::vector<Measured> operator()(const std::vector<Job>& jobs);
  size_t logged() const { return log_.size(); }
  int ran = 0, cached = 0;                       // new simulations run, answered by the log
  double seconds_run = 0, seconds_logged = 0;    // their run times

 private:
  std::string dir(int n) const;
  // With checkpoints: the directory of an earlier run of `key` by `command` that stopped after a
  // checkpoint (its checkpoint.in, no result logged), not yet taken by this run; "" for none.
  std::string resumable(const Job& j);
  void run_batch(const std::vector<Job>& jobs, const std::vector<size_t>& todo, size_t first, size_t last,
                 std::vector<Measured>& out);
  const RunSetup& s_;
  SimulationLog log_;
  Command command_;
  int next_ = 0, first_new_ = 0;  // the next new directory; those before first_new_ are of earlier runs
  std::vector<std::string> taken_;  // directories continued by this run
};

// calibration.md: targets asked and achieved, the stages, the simulation counts and times, and
// the deck lines of the parameters found.
std::string calibration_table(const Targets& tg, const Calibration& cal, const Simulations& sims, double wall,
                              const RunSetup& s);

}  // namespace fj::post
