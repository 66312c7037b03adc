// fjcalibrate: finds local flat-joint parameters for target apparent properties by running the
// project's decks (periodic-cell probes: examples/homogenisation/in.probe; uniaxial tension:
// examples/tension/in.tension). Thin command line over post/lib/calibrate.h; docs/fjcalibrate.md.
//
// Every finished simulation is appended to WORK/calibration.log (parameters, results, run time);
// a rerun of the same command replays the searches from the log and runs only what is missing.
#include <CLI/CLI.hpp>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fnv1a.h"
#include "analysis.h"
#include "calibrate.h"
#include "cli.h"
#include "output.h"
#include "readers.h"

namespace fs = std::filesystem;
using namespace fj::post;

namespace {

struct Setup {
  std::string cell, specimen, work, decks = FJ_SOURCE_DIR, liggghts;
  int np = 1, jobs = 1, max_new = -1;
  double erate = 0.1, cohesion = 30e6, probe_strain = 1e-5;
  long seed = 15485863;
};

struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* test_name(Test t) { return t == Test::probe ? "probe" : t == Test::compression ? "compression" : "tension"; }

std::string num(double v, int digits = 10) {
  if (std::isinf(v)) return "inf";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

bool ends_without_newline(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f || f.tellg() == 0) return false;
  f.seekg(-1, std::ios::end);
  char c = 0;
  f.get(c);
  return c != '\n';
}

// FNV-1a of a file's bytes: the log's setup names the cell and specimen by content.
std::string file_hash(const std::string& path) {
  if (path.empty()) return "-";
  std::ifstream f(path, std::ios::binary);
  std::uint64_t h = fj::kFnvBasis;
  char b[65536];
  while (f.read(b, sizeof b) || f.gcount() > 0) {
    h = fj::fnv1a(b, static_cast<std::size_t>(f.gcount()), h);
    if (!f) break;
  }
  char out[32];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

// The simulation log: a `# setup` line, then one line per finished simulation, `key | results`.
class Log {
 public:
  // `setup` names what the results depend on besides a job's parameters (files, rates, decks);
  // a log written for another setup is refused rather than answered from.
  Log(const std::string& path, const std::string& setup) : path_(path) {
    if (fs::exists(path)) read(setup);
    const bool fresh = !fs::exists(path) || fs::file_size(path) == 0;
    std::ofstream out(path, std::ios::app);
    if (fresh) out << "# setup " << setup << "\n";
    else if (ends_without_newline(path)) out << "\n";  // a torn last line stays alone on its line
    if (!out.flush()) throw std::runtime_error(path + ": cannot write the simulation log");
  }
  static std::string key(const Job& j) {
    std::string k = std::string(test_name(j.test)) + " gap " + num(j.p.gap) + " E " + num(j.p.E) + " K " + num(j.p.K);
    if (j.test == Test::tension) k += " sigma0 " + num(j.p.sigma0) + " m " + num(j.p.m);
    return k;
  }
  const Measured* find(const std::string& k) const {
    const auto it = done_.find(k);
    return it == done_.end() ? nullptr : &it->second;
  }
  void add(const std::string& k, const Measured& m) {
    std::ofstream out(path_, std::ios::app);
    out << log_line(k, m) << "\n";
    out.flush();
    if (!out) throw std::runtime_error(path_ + ": cannot append to the simulation log");
    done_[k] = m;
  }
  size_t size() const { return done_.size(); }

 private:
  // Replays the log: a line that is not whole (torn by a kill, a value missing, a failed result)
  // is named with file:line and its simulation runs again (docs/fjcalibrate.md).
  void read(const std::string& setup) {
    LineReader in(path_);
    const char *b, *e;
    std::string k, why;
    Measured m;
    while (in.next(b, e)) {
      const std::string line(b, e);
      if (line.empty()) continue;
      if (in.line() == 1) {
        if (line.rfind("# setup ", 0) != 0)
          throw std::runtime_error(path_ + " has no '# setup' line: not a log of this fjcalibrate; give a new --work");
        if (line != "# setup " + setup)
          throw std::runtime_error(path_ + " was written for another setup (" + line.substr(8) + "; now " + setup +
                                   "): give a new --work");
        continue;
      }
      if (parse_log_line(line, k, m, &why)) done_[k] = m;
      else
        std::fprintf(stderr, "fjcalibrate: warning: %s:%ld: %s; this line is not used: its simulation runs again\n",
                     path_.c_str(), in.line(), why.c_str());
    }
  }
  std::string path_;
  std::map<std::string, Measured> done_;
};

// ---- simulations in process groups that die with fjcalibrate
// Each simulation runs under a supervisor: a child that leads a new process group holding
// /bin/sh, mpirun and the LIGGGHTS ranks. The kernel sends it SIGTERM when fjcalibrate dies, by
// SIGKILL too (PR_SET_PDEATHSIG), and it then kills its whole group. SIGINT, SIGTERM and SIGHUP
// to fjcalibrate are forwarded to every running group before fjcalibrate ends by the same signal.
constexpr int kMaxGroups = 1024;
volatile sig_atomic_t g_groups[kMaxGroups];  // process group ids of running simulations, 0 = free

void kill_own_group(int) {
  kill(0, SIGKILL);  // the supervisor, sh, mpirun and the ranks
  _exit(137);
}

void forward_and_exit(int sig) {
  for (int i = 0; i < kMaxGroups; ++i)
    if (g_groups[i] > 0) kill(-static_cast<pid_t>(g_groups[i]), SIGKILL);
  signal(sig, SIG_DFL);
  raise(sig);
}

void on_signals(void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

// The supervisor, after fork: async-signal-safe calls only until exec.
[[noreturn]] void supervise(const char* cmd, pid_t parent) {
  setpgid(0, 0);
  on_signals(kill_own_group);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) kill_own_group(0);  // fjcalibrate died before prctl
  const pid_t sh = fork();
  if (sh == 0) {
    on_signals(SIG_DFL);
    signal(SIGXFSZ, SIG_DFL);  // fjcalibrate ignores it (post/lib/output.h); LIGGGHTS gets the default
    execl("/bin/sh", "sh", "-c", cmd, static_cast<char*>(nullptr));
    _exit(127);
  }
  if (sh < 0) _exit(126);
  int status = 0;
  while (waitpid(sh, &status, 0) < 0 && errno == EINTR) {
  }
  _exit(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
}

void track_group(pid_t pgid, bool running) {
  for (int i = 0; i < kMaxGroups; ++i)
    if (g_groups[i] == (running ? 0 : pgid)) {
      g_groups[i] = running ? pgid : 0;
      return;
    }
}

// Starts `cmd` under a supervisor in its own process group; -1 when fork fails.
pid_t start_group(const std::string& cmd) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) supervise(cmd.c_str(), parent);
  if (pid < 0) return -1;
  setpgid(pid, pid);  // also here: no window in which a forwarded signal misses the group
  track_group(pid, true);
  return pid;
}

int wait_group(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  kill(-pid, SIGKILL);  // anything the simulation left running in its group
  track_group(pid, false);
  return status;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The command that runs one simulation in `dir`.
std::string command(const Setup& s, const Job& j, const std::string& dir) {
  std::ostringstream c;
  c << "cd " << quote(dir) << " && mpirun -np " << s.np << " " << quote(s.liggghts) << " -log log -echo none";
  if (j.test == Test::tension) {
    c << " -var common " << quote(s.decks + "/examples/common") << " -var data " << quote(s.specimen) << " -var erate "
      << num(s.erate) << " -var gap " << num(j.p.gap) << " -var fjE " << num(j.p.E) << " -var fjK " << num(j.p.K)
      << " -var fjc " << num(s.cohesion) << " -var sigma0 " << num(j.p.sigma0) << " -var m " << num(j.p.m)
      << " -var seed " << s.seed << " -in " << quote(s.decks + "/examples/tension/in.tension");
  } else {
    const double eps = j.test == Test::compression ? -s.probe_strain : s.probe_strain;
    c << " -var data " << quote(s.cell) << " -var gap " << num(j.p.gap) << " -var E1 " << num(j.p.E) << " -var K1 "
      << num(j.p.K) << " -var eps " << num(eps) << " -in " << quote(s.decks + "/examples/homogenisation/in.probe");
  }
  c << " > screen 2>&1";
  return c.str();
}

Measured read_result(const Job& j, const std::string& dir) {
  Measured m;
  if (j.test == Test::tension) {
    const Series s = read_series(dir + "/tension_series.txt");
    const TensionResult t = analyse_tension(s.column("gauge_strain"), s.column("stress_Pa"));
    m.E = t.fit.slope, m.strength = t.peak_stress, m.es_ratio = t.ratio;
  } else {
    const Series s = read_series(dir + "/probe_series.txt");
    const ProbeRows rows = probe_rows(s);
    if (s.has("relaxed"))
      for (double v : s.column("relaxed"))
        if (v != 1) { m.error = dir + "/probe_series.txt: a probe did not relax (raise -var maxchunks)"; return m; }
    const ProbeResult p = analyse_probes(rows.strain, rows.stress);
    m.E = p.e_mean, m.nu = p.nu_mean;
  }
  m.ok = std::isfinite(m.E);
  if (!m.ok) m.error = dir + ": no finite result";
  return m;
}

class Simulations {
 public:
  Simulations(const Setup& s, const std::string& setup) : s_(s), log_(s.work + "/calibration.log", setup) {
    fs::create_directories(s.work + "/sims");
    while (fs::exists(dir(next_))) ++next_;
  }
  int ran = 0, cached = 0;
  size_t logged() const { return log_.size(); }
  double seconds_run = 0, seconds_logged = 0;

  std::vector<Measured> operator()(const std::vector<Job>& jobs) {
    std::vector<Measured> out(jobs.size());
    std::vector<size_t> todo;
    for (size_t i = 0; i < jobs.size(); ++i) {
      if (const Measured* m = log_.find(Log::key(jobs[i]))) {
        out[i] = *m, ++cached, seconds_logged += m->seconds;
      } else {
        bool dup = false;  // the same job twice in one batch runs once
        for (size_t t : todo) dup = dup || Log::key(jobs[t]) == Log::key(jobs[i]);
        if (!dup) todo.push_back(i);
      }
    }
    for (size_t first = 0; first < todo.size();) {
      size_t n = std::min(todo.size() - first, static_cast<size_t>(s_.jobs));
      if (s_.max_new >= 0) n = std::min(n, static_cast<size_t>(std::max(0, s_.max_new - ran)));
      if (n == 0) throw Interrupted("stopped after " + std::to_string(ran) + " new simulations (--max-simulations)");
      run_batch(jobs, todo, first, first + n, out);
      first += n;
    }
    for (size_t i = 0; i < jobs.size(); ++i)
      if (!out[i].ok && out[i].error.empty()) out[i] = *log_.find(Log::key(jobs[i]));
    return out;
  }

 private:
  std::string dir(int n) const {
    char b[32];
    std::snprintf(b, sizeof b, "%04d", n);
    return s_.work + "/sims/" + b;
  }

  void run_batch(const std::vector<Job>& jobs, const std::vector<size_t>& todo, size_t first, size_t last,
                 std::vector<Measured>& out) {
    struct Running { size_t i; pid_t pid; std::string dir; std::chrono::steady_clock::time_point t0; };
    std::vector<Running> running;
    for (size_t k = first; k < last; ++k) {
      const size_t i = todo[k];
      const std::string d = dir(next_++);
      fs::create_directories(d);
      const std::string cmd = command(s_, jobs[i], d);
      write_file(d + "/job.txt", Log::key(jobs[i]) + "\n" + cmd + "\n");
      std::printf("fjcalibrate: run %s  (%s)\n", Log::key(jobs[i]).c_str(), d.c_str());
      std::fflush(stdout);
      const pid_t pid = start_group(cmd);
      if (pid < 0) {
        for (auto& r : running) kill(-r.pid, SIGKILL), wait_group(r.pid);  // no child left behind
        throw std::runtime_error("cannot start /bin/sh for " + d);
      }
      running.push_back({i, pid, d, std::chrono::steady_clock::now()});
    }
    std::string failed;
    for (auto& r : running) {
      const int status = wait_group(r.pid);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.t0).count();
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        failed += (failed.empty() ? "" : "; ") + std::string("LIGGGHTS stopped in ") + r.dir + " (see " + r.dir + "/screen)";
        continue;
      }
      Measured m;
      try {
        m = read_result(jobs[r.i], r.dir);
      } catch (const std::exception& e) {
        failed += (failed.empty() ? "" : "; ") + std::string(e.what());
        continue;
      }
      if (!m.ok) {  // not logged: a rerun tries it again
        failed += (failed.empty() ? "" : "; ") + m.error;
        continue;
      }
      m.seconds = sec;
      log_.add(Log::key(jobs[r.i]), m);
      out[r.i] = m, ++ran, seconds_run += sec;
      std::printf("fjcalibrate: done %s in %.1f s: E %.5g nu %.4g strength %.5g E_s/E_ap %.4g\n",
                  Log::key(jobs[r.i]).c_str(), sec, m.E, m.nu, m.strength, m.es_ratio);
      std::fflush(stdout);
    }
    if (!failed.empty()) throw std::runtime_error(failed);
  }

  const Setup& s_;
  Log log_;
  int next_ = 0;
};

std::string table(const Targets& tg, const Calibration& cal, const Simulations& sims, double wall, const Setup& s) {
  std::ostringstream o;
  const Measured& el = tg.elastic == Test::probe ? cal.elastic : cal.tension;
  auto row = [&](const char* name, const Target& t, double got) {
    if (!t.set) return;
    const double e = target_error(t, got);
    char b[256];
    if (t.relative)
      std::snprintf(b, sizeof b, "| %s | %.6g | %.6g | %+.2f %% | %.3g %% | %s |\n", name, t.value, got, 100 * e, 100 * t.tol,
                    std::abs(e) <= t.tol ? "yes" : "no");
    else
      std::snprintf(b, sizeof b, "| %s | %.6g | %.6g | %+.4f | %.3g | %s |\n", name, t.value, got, e, t.tol,
                    std::abs(e) <= t.tol ? "yes" : "no");
    o << b;
  };
  o << "| target | asked | achieved | error | tolerance | reached |\n| --- | --- | --- | --- | --- | --- |\n";
  row(tg.elastic == Test::probe ? "E (periodic cell) [Pa]" : "E_ap (tension) [Pa]", tg.E, el.E);
  row("nu (periodic cell)", tg.nu, el.nu);
  row("apparent tensile strength [Pa]", tg.strength, cal.tension.strength);
  row("E_s / E_ap", tg.es_ratio, cal.tension.es_ratio);
  o << "\n| stage | quantity | target | achieved | parameter found | simulations | note |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& st : cal.stages) {
    char b[512];
    std::snprintf(b, sizeof b, "| %s | %s | %.6g | %.6g | %s | %d | %s |\n", st.name.c_str(), st.quantity.c_str(), st.target,
                  st.achieved, num(st.value).c_str(), st.simulations, st.note.c_str());
    o << b;
  }
  char b[512];
  std::snprintf(b, sizeof b,
                "\nsimulations: %d asked, %d run now (%.1f s of simulation), %d answered by the log (%.1f s when they ran); "
                "wall time of this run %.1f s\n",
                cal.simulations, sims.ran, sims.seconds_run, sims.cached, sims.seconds_logged, wall);
  o << b;
  o << (cal.all_reached ? "all targets reached\n" : "NOT all targets reached (see the stages)\n");
  const LocalParams& p = cal.params;
  o << "\ndeck lines (property values for one atom type):\n```\n";
  o << "fix fj1 all property/global flatjointYoungsModulus peratomtypepair 1 " << num(p.E) << "\n";
  o << "fix fj2 all property/global flatjointStiffnessRatio peratomtypepair 1 " << num(p.K) << "\n";
  if (tg.strength.set || tg.es_ratio.set) {
    o << "fix fj3 all property/global flatjointTensileStrength peratomtypepair 1 " << num(p.sigma0) << "\n";
    o << "fix fj4 all property/global flatjointCohesion peratomtypepair 1 " << num(s.cohesion) << "\n";
  }
  o << "fix fj7 all property/global flatjointInstallGap peratomtypepair 1 " << num(p.gap) << "\n";
  if (tg.strength.set || tg.es_ratio.set)
    o << "fix weibull all flatjoint/weibull seed " << s.seed << " m " << num(p.m) << " sigma0 " << num(p.sigma0)
      << " scatter tensile\n";
  o << "```\n";
  return o.str();
}

bool positive(const char* opt, double v, const char* range = "must be > 0") {
  if (v > 0) return true;
  std::fprintf(stderr, "fjcalibrate: %s %g: %s\n", opt, v, range);
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  ignore_file_size_signal();
  on_signals(forward_and_exit);
  CLI::App app{"fjcalibrate: local flat-joint parameters for target apparent properties (seed Fig. 4, section 4.2)"};
  Setup s;
  Targets tg;
  LocalParams start;
  Limits lim;
  std::string elastic, start_m = "inf";
  app.add_option("--work", s.work, "directory for the simulation log, the simulations and the result (reused to resume)")->required();
  app.add_option("--cell", s.cell, "periodic cell (fj_pack --periodic xyz) for E and nu by probes");
  app.add_option("--specimen", s.specimen, "tension specimen (examples/common/make_specimen.sh) for strength, E_s / E_ap");
  app.add_option("--E", tg.E.value, "target Young's modulus [Pa]");
  app.add_option("--nu", tg.nu.value, "target Poisson's ratio (periodic cell)");
  app.add_option("--strength", tg.strength.value, "target apparent tensile strength [Pa]");
  app.add_option("--es-ratio", tg.es_ratio.value, "target E_s / E_ap (non-linearity; Weibull m)");
  app.add_option("--tol-E", tg.E.tol, "relative tolerance on E")->default_val(0.01);
  app.add_option("--tol-nu", tg.nu.tol, "absolute tolerance on nu")->default_val(0.005);
  app.add_option("--tol-strength", tg.strength.tol, "relative tolerance on the strength")->default_val(0.02);
  app.add_option("--tol-es", tg.es_ratio.tol, "absolute tolerance on E_s / E_ap")->default_val(0.02);
  app.add_option("--elastic", elastic, "where E is measured: probe (periodic cell) or tension [probe with --cell]");
  app.add_flag("--match-gap", tg.match_gap, "first raise the gap until compression and tension probes agree");
  app.add_option("--gap-tol", tg.gap_tol, "accepted |E_c / E_t - 1|")->capture_default_str();
  app.add_option("--gap", start.gap, "installation gap to start from [m]")->capture_default_str();
  app.add_option("--start-E", start.E, "E* to start from [Pa]")->capture_default_str();
  app.add_option("--start-K", start.K, "K* to start from")->capture_default_str();
  app.add_option("--start-sigma0", start.sigma0, "local tensile strength / Weibull scale to start from [Pa]")->capture_default_str();
  app.add_option("--start-m", start_m, "Weibull modulus to start from (inf = uniform)")->capture_default_str();
  app.add_option("--cohesion", s.cohesion, "local cohesion c, kept [Pa]")->capture_default_str();
  app.add_option("--erate", s.erate, "tension strain rate [1/s]")->capture_default_str();
  app.add_option("--seed", s.seed, "Weibull seed")->capture_default_str();
  app.add_option("--K-max", lim.K_hi, "largest K* searched")->capture_default_str();
  app.add_option("--m-min", lim.m_lo, "smallest Weibull modulus searched")->capture_default_str();
  app.add_option("--np", s.np, "MPI ranks per simulation")->capture_default_str();
  app.add_option("--jobs", s.jobs, "simulations side by side [cores / np]");
  app.add_option("--max-simulations", s.max_new, "stop after this many new simulations (resume by rerunning)");
  app.add_option("--decks", s.decks, "source tree with examples/ (the decks)")->capture_default_str();
  if (const int status = cli::parse(app, argc, argv, "fjcalibrate"); status >= 0) return status;

  tg.E.set = app.count("--E") > 0, tg.nu.set = app.count("--nu") > 0;
  tg.strength.set = app.count("--strength") > 0, tg.es_ratio.set = app.count("--es-ratio") > 0;
  tg.nu.relative = tg.es_ratio.relative = false;
  if (!app.count("--jobs")) s.jobs = std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)) / std::max(1, s.np));
  try {
    size_t used = 0;
    start.m = start_m == "inf" ? kInf : std::stod(start_m, &used);
    if (start_m != "inf" && used != start_m.size()) start.m = -1;
  } catch (...) {
    start.m = -1;
  }
  if (elastic.empty()) elastic = s.cell.empty() ? "tension" : "probe";
  bool ok = true;
  if (elastic != "probe" && elastic != "tension") {
    std::fprintf(stderr, "fjcalibrate: --elastic %s: allowed probe, tension\n", elastic.c_str());
    ok = false;
  }
  tg.elastic = elastic == "probe" ? Test::probe : Test::tension;
  if (!tg.E.set && !tg.nu.set && !tg.strength.set && !tg.es_ratio.set && !tg.match_gap) {
    std::fprintf(stderr, "fjcalibrate: no target: give --E, --nu, --strength, --es-ratio or --match-gap\n");
    ok = false;
  }
  if ((tg.nu.set || tg.match_gap || (tg.E.set && tg.elastic == Test::probe)) && s.cell.empty()) {
    std::fprintf(stderr, "fjcalibrate: --nu, --match-gap and --E with --elastic probe need --cell (a periodic cell)\n");
    ok = false;
  }
  if ((tg.strength.set || tg.es_ratio.set || tg.elastic == Test::tension) && s.specimen.empty()) {
    std::fprintf(stderr, "fjcalibrate: --strength, --es-ratio and --elastic tension need --specimen (a tension specimen)\n");
    ok = false;
  }
  if (tg.nu.set && !(tg.nu.value > -1 && tg.nu.value < 0.5)) {
    std::fprintf(stderr, "fjcalibrate: --nu %g: allowed (-1, 0.5)\n", tg.nu.value);
    ok = false;
  }
  if (tg.es_ratio.set && !(tg.es_ratio.value > 0 && tg.es_ratio.value <= 1)) {
    std::fprintf(stderr, "fjcalibrate: --es-ratio %g: allowed (0, 1]\n", tg.es_ratio.value);
    ok = false;
  }
  if (!(start.m > 0)) {
    std::fprintf(stderr, "fjcalibrate: --start-m %s: must be > 0 or inf\n", start_m.c_str());
    ok = false;
  }
  if (tg.E.set) ok = positive("--E", tg.E.value) && ok;
  if (tg.strength.set) ok = positive("--strength", tg.strength.value) && ok;
  ok = positive("--start-E", start.E) && positive("--start-K", start.K) && positive("--start-sigma0", start.sigma0) &&
       positive("--gap", start.gap) && positive("--erate", s.erate) && ok;
  ok = positive("--tol-E", tg.E.tol) && positive("--tol-nu", tg.nu.tol) && positive("--tol-strength", tg.strength.tol) &&
       positive("--tol-es", tg.es_ratio.tol) && ok;
  if (!(lim.K_hi > lim.K_lo)) {
    std::fprintf(stderr, "fjcalibrate: --K-max %g: must be > %g\n", lim.K_hi, lim.K_lo);
    ok = false;
  } else if (!(start.K >= lim.K_lo && start.K <= lim.K_hi)) {
    std::fprintf(stderr, "fjcalibrate: --start-K %g: allowed [%g, %g] (--K-max)\n", start.K, lim.K_lo, lim.K_hi);
    ok = false;
  }
  if (tg.match_gap) ok = positive("--gap-tol", tg.gap_tol) && ok;
  if (tg.nu.set && tg.elastic == Test::tension) {
    std::fprintf(stderr, "fjcalibrate: --nu with --elastic tension: the tension deck measures no lateral strain; use --elastic probe with --cell\n");
    ok = false;
  }
  if (!(lim.m_lo >= 1)) {
    std::fprintf(stderr, "fjcalibrate: --m-min %g: must be >= 1\n", lim.m_lo);
    ok = false;
  }
  if (s.np < 1 || s.jobs < 1) {
    std::fprintf(stderr, "fjcalibrate: --np %d / --jobs %d: must be >= 1\n", s.np, s.jobs);
    ok = false;
  }
  for (const std::string* f : {&s.cell, &s.specimen})
    if (!f->empty() && !fs::is_regular_file(*f)) {
      std::fprintf(stderr, "fjcalibrate: %s: no such file\n", f->c_str());
      ok = false;
    }
  for (const char* d : {"/examples/homogenisation/in.probe", "/examples/tension/in.tension", "/examples/common/specimen.in"})
    if (!fs::is_regular_file(s.decks + d)) {
      std::fprintf(stderr, "fjcalibrate: --decks %s: no %s\n", s.decks.c_str(), d);
      ok = false;
    }
  if (!ok) return 2;
  if (!s.cell.empty()) s.cell = fs::absolute(s.cell).string();
  if (!s.specimen.empty()) s.specimen = fs::absolute(s.specimen).string();
  s.work = fs::absolute(s.work).string();
  s.liggghts = (fs::path(fs::canonical("/proc/self/exe")).parent_path() / "liggghts-fj").string();
  if (!fs::is_regular_file(s.liggghts)) {
    std::fprintf(stderr, "fjcalibrate: %s not found next to fjcalibrate\n", s.liggghts.c_str());
    return 2;
  }
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0), setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  setenv("OMPI_MCA_rmaps_base_oversubscribe", "1", 0);
  setenv("OMPI_MCA_hwloc_base_binding_policy", "none", 0);  // side-by-side runs must not share core 0

  const auto t0 = std::chrono::steady_clock::now();
  try {
    fs::create_directories(s.work);
    fs::remove(s.work + "/calibration.md");  // a result of an earlier run must not look current
    const std::string setup = "cell " + file_hash(s.cell) + " specimen " + file_hash(s.specimen) + " erate " + num(s.erate) +
                              " cohesion " + num(s.cohesion) + " seed " + std::to_string(s.seed) + " probe_strain " +
                              num(s.probe_strain) + " probe_deck " + file_hash(s.decks + "/examples/homogenisation/in.probe") +
                              " tension_deck " + file_hash(s.decks + "/examples/tension/in.tension") + " specimen_deck " +
                              file_hash(s.decks + "/examples/common/specimen.in");
    Simulations sims(s, setup);
    std::printf("fjcalibrate: %zu simulations in the log %s/calibration.log\n", sims.logged(), s.work.c_str());
    const Calibration cal = calibrate(tg, start, [&](const std::vector<Job>& j) { return sims(j); }, lim);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string t = table(tg, cal, sims, wall, s);
    const std::string out = s.work + "/calibration.md";
    write_file(out, t);
    std::printf("\n%s\nfjcalibrate: wrote %s\n", t.c_str(), out.c_str());
    return finish("fjcalibrate", cal.all_reached ? 0 : 1);
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "fjcalibrate: %s; rerun the same command to resume from %s/calibration.log\n", e.what(), s.work.c_str());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fjcalibrate: %s; finished simulations are kept in %s/calibration.log\n", e.what(), s.work.c_str());
    return 1;
  }
}
