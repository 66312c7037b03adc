#include "calibrate_run.h"

#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "analysis.h"
#include "fnv1a.h"
#include "output.h"
#include "readers.h"
#include "text.h"

namespace fs = std::filesystem;

namespace fj::post {
namespace {

// Parameters in keys and commands: 10 digits ("inf" for a uniform strength, m = inf).
std::string num(double v) { return number_text(v, 10); }

bool ends_without_newline(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f || f.tellg() == 0) return false;
  f.seekg(-1, std::ios::end);
  char c = 0;
  f.get(c);
  return c != '\n';
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

const char* test_name(Test t) {
  switch (t) {
    case Test::probe: return "probe";
    case Test::compression: return "compression";
    case Test::tension: return "tension";
    case Test::wst: return "wst";
  }
  return "?";
}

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

namespace {
// The WST part of the setup line: the prisms by content in their order (a job's packing is its
// index), the deck, rate and opening limit; one prism gives the line of before several were allowed.
std::string wst_setup(const RunSetup& s) {
  if (s.wst_specimens.empty()) return "";
  std::string t = " wst_specimen";
  for (const std::string& f : s.wst_specimens) t += " " + file_hash(f);
  return t + " wst_deck " + file_hash(s.decks + "/examples/wst/in.wst") + " wst_rate " + num(s.wst_rate) + " wst_maxopen " +
         num(s.wst_maxopen);
}
}  // namespace

std::string setup_text(const RunSetup& s) {
  return "cell " + file_hash(s.cell) + " specimen " + file_hash(s.specimen) + " erate " + num(s.erate) + " cohesion " +
         num(s.cohesion) + " seed " + std::to_string(s.seed) + " probe_strain " + num(s.probe_strain) + " probe_deck " +
         file_hash(s.decks + "/examples/homogenisation/in.probe") + " tension_deck " +
         file_hash(s.decks + "/examples/tension/in.tension") + " specimen_deck " +
         file_hash(s.decks + "/examples/common/specimen.in") + " materials_deck " +
         file_hash(s.decks + "/examples/common/materials_mgo.in") + (s.static_probes ? " probes static" : "") +
         (s.softening ? " gII_ratio " + num(s.gII_ratio) : "") +
         (s.tension_stop != kTensionStopDeck ? " tension_stop " + num(s.tension_stop) : "") +
         wst_setup(s) + (s.checkpoint > 0 ? " checkpoint " + std::to_string(s.checkpoint) : "");
}

SimulationLog::SimulationLog(const std::string& path, const std::string& setup) : path_(path) {
  if (fs::exists(path)) read(setup);
  const bool fresh = !fs::exists(path) || fs::file_size(path) == 0;
  std::ofstream out(path, std::ios::app);
  if (fresh) out << "# setup " << setup << "\n";
  else if (ends_without_newline(path)) out << "\n";  // a torn last line stays alone on its line
  if (!out.flush()) throw std::runtime_error(path + ": cannot write the simulation log");
}

std::string SimulationLog::key(const Job& j) {
  std::string k = std::string(test_name(j.test)) + " gap " + num(j.p.gap) + " E " + num(j.p.E) + " K " + num(j.p.K);
  if (j.test == Test::tension || j.test == Test::wst) k += " sigma0 " + num(j.p.sigma0) + " m " + num(j.p.m);
  if (j.p.gI > 0) k += " gI " + num(j.p.gI);  // brittle keys as before: older logs still answer
  if (j.test == Test::wst && j.packing > 0) k += " packing " + std::to_string(j.packing);  // the first prism's as before
  return k;
}

const Measured* SimulationLog::find(const std::string& k) const {
  const auto it = done_.find(k);
  return it == done_.end() ? nullptr : &it->second;
}

void SimulationLog::add(const std::string& k, const Measured& m) {
  std::ofstream out(path_, std::ios::app);
  out << log_line(k, m) << "\n";
  out.flush();
  if (!out) throw std::runtime_error(path_ + ": cannot append to the simulation log");
  done_[k] = m;
}

// Replays the log: a line that is not whole (torn by a kill, a value missing, a failed result)
// is named with file:line and its simulation runs again (docs/fjcalibrate.md).
void SimulationLog::read(const std::string& setup) {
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

namespace {
// The softening elements' deck variables of a job with G_I > 0 (materials_mgo.in: gI, gII).
std::string softening_vars(const RunSetup& s, const Job& j) {
  if (!(j.p.gI > 0)) return "";
  return " -var gI " + num(j.p.gI) + " -var gII " + num(s.gII_ratio * j.p.gI);
}
}  // namespace

const char* done_line(Test t) {
  return t == Test::tension ? "TENSION: done" : t == Test::wst ? "WST: done" : "";
}

namespace {
// -var checkpoint of the decks that have checkpoints (the tension test and the WST), -var resume 1 to continue
std::string checkpoint_vars(const RunSetup& s, bool resume) {
  if (s.checkpoint <= 0) return "";
  return " -var checkpoint " + std::to_string(s.checkpoint) + (resume ? " -var resume 1" : "");
}
}  // namespace

std::string simulation_command(const RunSetup& s, const Job& j, const std::string& dir, bool resume) {
  if (resume && (s.checkpoint <= 0 || j.test == Test::probe || j.test == Test::compression))
    throw std::invalid_argument(std::string("a ") + test_name(j.test) + " simulation without checkpoints cannot be continued");
  std::ostringstream c;
  c << "cd " << quote(dir) << " && mpirun -np " << s.np << " " << quote(s.liggghts) << " -log log -echo none";
  if (j.test == Test::tension) {
    c << " -var common " << quote(s.decks + "/examples/common") << " -var data " << quote(s.specimen) << " -var erate "
      << num(s.erate) << " -var gap " << num(j.p.gap) << " -var fjE " << num(j.p.E) << " -var fjK " << num(j.p.K)
      << " -var fjc " << num(s.cohesion) << " -var sigma0 " << num(j.p.sigma0) << " -var m " << num(j.p.m)
      << " -var seed " << s.seed << softening_vars(s, j) << (s.tension_stop != kTensionStopDeck ? " -var stop " + num(s.tension_stop) : "")
      << checkpoint_vars(s, resume) << " -in " << quote(s.decks + "/examples/tension/in.tension");
  } else if (j.test == Test::wst) {
    if (j.packing < 0 || j.packing >= static_cast<int>(s.wst_specimens.size()))
      throw std::invalid_argument("WST packing " + std::to_string(j.packing) + ": the setup has " +
                                  std::to_string(s.wst_specimens.size()) + " WST prism(s)");
    c << " -var common " << quote(s.decks + "/examples/common") << " -var data " << quote(s.wst_specimens[j.packing]) << " -var rate "
      << num(s.wst_rate) << " -var maxopen " << num(s.wst_maxopen) << " -var gap " << num(j.p.gap) << " -var fjE "
      << num(j.p.E) << " -var fjK " << num(j.p.K) << " -var fjc " << num(s.cohesion) << " -var sigma0 " << num(j.p.sigma0)
      << " -var m " << num(j.p.m) << " -var seed " << s.seed << softening_vars(s, j) << checkpoint_vars(s, resume) << " -in "
      << quote(s.decks + "/examples/wst/in.wst");
  } else {
    const double eps = j.test == Test::compression ? -s.probe_strain : s.probe_strain;
    c << " -var data " << quote(s.cell) << " -var gap " << num(j.p.gap) << " -var E1 " << num(j.p.E) << " -var K1 "
      << num(j.p.K) << " -var eps " << num(eps) << (s.static_probes ? " -var static 1" : "") << " -in "
      << quote(s.decks + "/examples/homogenisation/in.probe");
  }
  c << (resume ? " >> screen 2>&1" : " > screen 2>&1");  // a continued run's screen after the stopped one's
  return c.str();
}

namespace {

std::string duration_text(double s) {
  const long t = std::lround(std::max(0.0, s));
  return t < 60 ? std::to_string(t) + " s" : std::to_string(t / 60) + " min " + std::to_string(t % 60) + " s";
}

// Calls `tick` every `every` seconds on its own thread until destroyed (none for every <= 0).
class Ticker {
 public:
  Ticker(double every, std::function<void()> tick) {
    if (every > 0)
      thread_ = std::thread([this, every, tick] {
        std::unique_lock<std::mutex> lock(mutex_);
        while (!wake_.wait_for(lock, std::chrono::duration<double>(every), [this] { return stop_; })) tick();
      });
  }
  ~Ticker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  Ticker(const Ticker&) = delete;
  Ticker& operator=(const Ticker&) = delete;

 private:
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
};

}  // namespace

namespace {
// The WST's opening limit as its series records it (in.wst writes "# @maxopen"), else in.wst's default.
double s_maxopen(const Series& s) { return s.meta.count("maxopen") ? s.meta.at("maxopen") : 1e-4; }

// G_f and sigma_NT of a finished WST from its series, with the geometry its deck wrote (the
// analysis of fjpost, post/lib/analysis.h); an error when F_H never fell to the cut-off.
Measured wst_result(const std::string& dir) {
  Measured m;
  const Series s = read_series_segments(dir + "/wst_series.txt");
  WstGeometry g;
  for (const WstMetaKey& k : kWstMetaKeys) {  // fjpost's geometry lines (G_f and sigma_NT do not need E)
    if (k.field == &WstGeometry::youngs_modulus) continue;
    if (!s.meta.count(k.key)) { m.error = dir + "/wst_series.txt: no '# @" + std::string(k.key) + "' line"; return m; }
    g.*k.field = s.meta.at(k.key);
  }
  const WstResult w = analyse_wst(s.column("opening"), s.column("fh"), g);
  if (!w.reached_cutoff) {
    m.error = dir + ": the WST reached its opening limit " + number_text(s_maxopen(s)) + " m before F_H fell to " +
              number_text(g.cutoff) + " of its peak: G_f " + number_text(w.gf, 4) +
              " J/m^2 is a lower bound; give a larger --wst-maxopen";
    return m;
  }
  m.gf = w.gf, m.sigma_nt = w.sigma_nt, m.ok = std::isfinite(w.gf);
  if (!m.ok) m.error = dir + ": no finite G_f";
  return m;
}
}  // namespace

std::string progress_text(const Job& j, const std::string& dir, double seconds) {
  const std::string base = std::string(test_name(j.test)) + " (" + dir.substr(dir.find_last_of('/') + 1) + ")";
  try {
    if (j.test == Test::tension) {
      if (!fs::exists(dir + "/tension_series.txt")) return "";
      const Series s = read_series_segments(dir + "/tension_series.txt");
      const auto& e = s.column("grip_strain");
      const auto& sg = s.column("stress_Pa");
      if (e.empty()) return "";
      const double limit = 1e-3, peak = *std::max_element(sg.begin(), sg.end());
      const double left = e.back() > 0 ? seconds * (limit - e.back()) / e.back() : kNaN;
      return base + ": grip strain " + number_text(e.back(), 3) + " = " + number_text(100 * e.back() / limit, 3) +
             " % of the " + number_text(limit) + " limit, stress " + number_text(sg.back() * 1e-6, 4) + " MPa (peak " +
             number_text(peak * 1e-6, 4) + " MPa), " + duration_text(seconds) +
             (std::isfinite(left) ? ", at most " + duration_text(left) + " left (it stops after the peak)" : "");
    }
    if (j.test == Test::wst) {
      if (!fs::exists(dir + "/wst_series.txt")) return "";
      const Series s = read_series_segments(dir + "/wst_series.txt");
      const auto& d = s.column("opening");
      const auto& f = s.column("fh");
      if (d.empty()) return "";
      const double peak = *std::max_element(f.begin(), f.end());
      return base + ": opening " + number_text(d.back() * 1e6, 3) + " um of at most " + number_text(s_maxopen(s) * 1e6, 3) +
             " um, F_H " + number_text(f.back(), 4) + " N (peak " + number_text(peak, 4) + " N), " + duration_text(seconds) +
             " (it stops when F_H falls below the cut-off after the peak)";
    }
    if (!fs::exists(dir + "/probe_series.txt")) return base + ": " + duration_text(seconds);
    const Series s = read_series(dir + "/probe_series.txt");
    return base + ": " + std::to_string(s.rows()) + " probe rows written, " + duration_text(seconds);
  } catch (const std::exception&) {
    return "";  // a file being written: the next tick reads it whole
  }
}

Measured read_result(const Job& j, const std::string& dir) {
  if (j.test == Test::wst) return wst_result(dir);
  Measured m;
  if (j.test == Test::tension) {
    const Series s = read_series_segments(dir + "/tension_series.txt");
    const TensionResult t = analyse_tension(s.column("gauge_strain"), s.column("stress_Pa"));
    m.E = t.fit.slope, m.strength = t.peak_stress, m.es_ratio = t.ratio;
  } else if (fs::exists(dir + "/static.json")) {  // in.probe -var static 1: flatjoint/stiffness
    std::ifstream f(dir + "/static.json");
    const nlohmann::json js = nlohmann::json::parse(f, nullptr, false);
    if (js.is_discarded() || !js.contains("normal_block")) {
      m.error = dir + "/static.json: not a flatjoint/stiffness result";
      return m;
    }
    // the normal block, as the dynamic probes measure it
    m.E = js["normal_block"]["E_mean_Pa"].get<double>(), m.nu = js["normal_block"]["nu_mean"].get<double>();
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

Simulations::Simulations(const RunSetup& s, const std::string& setup, Command command)
    : s_(s), log_(s.work + "/calibration.log", setup), command_(std::move(command)) {
  if (!command_) command_ = [this](const Job& j, const std::string& d, bool r) { return simulation_command(s_, j, d, r); };
  fs::create_directories(s.work + "/sims");
  while (fs::exists(dir(next_))) ++next_;
  first_new_ = next_;
}

std::string Simulations::resumable(const Job& j) {
  if (s_.checkpoint <= 0 || !*done_line(j.test)) return "";
  const std::string key = SimulationLog::key(j);
  for (int n = first_new_ - 1; n >= 0; --n) {  // the latest first
    const std::string d = dir(n);
    if (std::find(taken_.begin(), taken_.end(), d) != taken_.end() || !fs::exists(d + "/checkpoint.in")) continue;
    std::ifstream f(d + "/job.txt");
    std::string k, cmd;
    if (std::getline(f, k) && std::getline(f, cmd) && k == key && cmd == command_(j, d, false)) return d;
  }
  return "";
}

std::vector<Measured> Simulations::operator()(const std::vector<Job>& jobs) {
  std::vector<Measured> out(jobs.size());
  std::vector<size_t> todo;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (const Measured* m = log_.find(SimulationLog::key(jobs[i]))) {
      out[i] = *m, ++cached, seconds_logged += m->seconds;
    } else {
      bool dup = false;  // the same job twice in one batch runs once
      for (size_t t : todo) dup = dup || SimulationLog::key(jobs[t]) == SimulationLog::key(jobs[i]);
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
    if (!out[i].ok && out[i].error.empty()) out[i] = *log_.find(SimulationLog::key(jobs[i]));
  return out;
}

std::string Simulations::dir(int n) const {
  char b[32];
  std::snprintf(b, sizeof b, "%04d", n);
  return s_.work + "/sims/" + b;
}

namespace {
double epoch_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// The last write into `dir` (its files' modification times), seconds since the epoch; 0 for none.
double last_write(const std::string& dir) {
  double t = 0;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir, ec)) {
    struct stat st {};
    if (stat(f.path().c_str(), &st) == 0) t = std::max(t, st.st_mtim.tv_sec + 1e-9 * st.st_mtim.tv_nsec);
  }
  return t;
}

void append_line(const std::string& path, const std::string& line) {
  std::ofstream out(path, std::ios::app);
  out << line << "\n";
  if (!out.flush()) throw std::runtime_error(path + ": cannot append");
}

// DIR/segments.txt: "start T" when a segment of a simulation with checkpoints starts, "end T"
// once it is known to have stopped (T seconds since the epoch); the seconds of the ended ones.
double ended_segments_seconds(const std::string& dir) {
  std::ifstream f(dir + "/segments.txt");
  std::string what;
  double t = 0, start = -1, sum = 0;
  while (f >> what >> t) {
    if (what == "start") start = t;
    else if (what == "end" && start >= 0) sum += std::max(0.0, t - start), start = -1;
  }
  return sum;
}

// Before a stopped simulation continues: its segment ended at the last write into its directory,
// the restart files LIGGGHTS writes when a signal ends it (restart_forced_*) go, and its LIGGGHTS
// log moves aside to log.K (K the first free).
void close_stopped_segment(const std::string& dir) {
  const double end_time = last_write(dir);
  if (!(end_time > 0)) throw std::runtime_error(dir + ": cannot read the times of its files (the stopped segment's end)");
  char end[64];
  std::snprintf(end, sizeof end, "end %.3f", end_time);
  append_line(dir + "/segments.txt", end);
  for (const auto& f : fs::directory_iterator(dir))
    if (f.path().filename().string().rfind("restart_forced_", 0) == 0) fs::remove(f.path());
  if (!fs::exists(dir + "/log")) return;
  int k = 1;
  while (fs::exists(dir + "/log." + std::to_string(k))) ++k;
  fs::rename(dir + "/log", dir + "/log." + std::to_string(k));
}

// The step of the checkpoint that DIR/checkpoint.in names ("variable ck equal S"), "?" if unreadable.
std::string checkpoint_step(const std::string& dir) {
  std::ifstream f(dir + "/checkpoint.in");
  std::string a, b, c, s;
  return f >> a >> b >> c >> s && a == "variable" && b == "ck" ? s : "?";
}

std::uintmax_t screen_size(const std::string& dir) {
  std::error_code ec;
  const std::uintmax_t n = fs::file_size(dir + "/screen", ec);
  return ec ? 0 : n;
}

// Whether DIR/screen holds `line` after its first `from` bytes (those of the segments before).
bool screen_holds(const std::string& dir, const std::string& line, std::uintmax_t from) {
  std::ifstream f(dir + "/screen");
  f.seekg(static_cast<std::streamoff>(from));
  std::string l;
  while (std::getline(f, l))
    if (l == line) return true;
  return false;
}
}  // namespace

void Simulations::run_batch(const std::vector<Job>& jobs, const std::vector<size_t>& todo, size_t first, size_t last,
               std::vector<Measured>& out) {
  struct Running { size_t i; pid_t pid; std::string dir; std::chrono::steady_clock::time_point t0; double before; std::uintmax_t screen0; std::string ck; };
  std::vector<Running> running;
  for (size_t k = first; k < last; ++k) {
    const size_t i = todo[k];
    const std::string earlier = resumable(jobs[i]);
    const bool resume = !earlier.empty();
    const std::string d = resume ? earlier : dir(next_++);
    const std::string cmd = command_(jobs[i], d, resume);
    if (resume) {
      taken_.push_back(d);
      close_stopped_segment(d);
      std::printf("fjcalibrate: continue %s  (%s, from its checkpoint at step %s)\n", SimulationLog::key(jobs[i]).c_str(),
                  d.c_str(), checkpoint_step(d).c_str());
    } else {
      fs::create_directories(d);
      write_file(d + "/job.txt", SimulationLog::key(jobs[i]) + "\n" + cmd + "\n");
      std::printf("fjcalibrate: run %s  (%s)\n", SimulationLog::key(jobs[i]).c_str(), d.c_str());
    }
    const std::uintmax_t screen0 = resume ? screen_size(d) : 0;  // a continued run appends to the screen
    const std::string ck = resume ? checkpoint_step(d) : "";
    if (s_.checkpoint > 0) {
      char start[64];
      std::snprintf(start, sizeof start, "start %.3f", epoch_seconds());
      append_line(d + "/segments.txt", start);
    }
    std::fflush(stdout);
    const pid_t pid = start_group(cmd);
    if (pid < 0) {
      for (auto& r : running) kill(-r.pid, SIGKILL), wait_group(r.pid);  // no child left behind
      throw std::runtime_error("cannot start /bin/sh for " + d);
    }
    running.push_back({i, pid, d, std::chrono::steady_clock::now(), resume ? ended_segments_seconds(d) : 0.0, screen0, ck});
  }
  std::string failed;
  std::vector<char> finished(running.size(), 0);
  std::mutex finished_mutex;
  const Ticker progress(s_.progress_every, [&] {  // a line per running simulation while they run
    for (size_t k = 0; k < running.size(); ++k) {
      {
        std::lock_guard<std::mutex> lock(finished_mutex);
        if (finished[k]) continue;
      }
      const double sec = running[k].before + std::chrono::duration<double>(std::chrono::steady_clock::now() - running[k].t0).count();
      const std::string line = progress_text(jobs[running[k].i], running[k].dir, sec);
      if (!line.empty()) std::printf("fjcalibrate: progress: %s\n", line.c_str()), std::fflush(stdout);
    }
  });
  for (size_t k = 0; k < running.size(); ++k) {
    Running& r = running[k];
    const int status = wait_group(r.pid);
    {
      std::lock_guard<std::mutex> lock(finished_mutex);
      finished[k] = 1;
    }
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.t0).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      failed += (failed.empty() ? "" : "; ") + std::string("LIGGGHTS stopped in ") + r.dir + " (see " + r.dir + "/screen)" +
                (r.ck.empty() ? "" : ", continued from its checkpoint at step " + r.ck + "; to run it again from the start instead, remove " +
                                         r.dir + "/checkpoint.in");
      continue;
    }
    const std::string done = done_line(jobs[r.i].test);
    if (!done.empty() && !screen_holds(r.dir, done, r.screen0)) {  // LIGGGHTS ends with status 0 on SIGTERM
      failed += (failed.empty() ? "" : "; ") + std::string("LIGGGHTS ended in ") + r.dir + " before the test did (no '" + done +
                "' in its screen)" + (s_.checkpoint > 0 ? ": run fjcalibrate again to continue from its last checkpoint" : ": not logged, it runs again");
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
    m.seconds = sec + r.before;  // with the segments before a stop
    log_.add(SimulationLog::key(jobs[r.i]), m);
    out[r.i] = m, ++ran, seconds_run += m.seconds;
    if (jobs[r.i].test == Test::wst)
      std::printf("fjcalibrate: done %s in %.1f s: G_f %.5g J/m^2 sigma_NT %.5g Pa\n", SimulationLog::key(jobs[r.i]).c_str(), m.seconds,
                  m.gf, m.sigma_nt);
    else
      std::printf("fjcalibrate: done %s in %.1f s: E %.5g nu %.4g strength %.5g E_s/E_ap %.4g\n",
                  SimulationLog::key(jobs[r.i]).c_str(), m.seconds, m.E, m.nu, m.strength, m.es_ratio);
    std::fflush(stdout);
  }
  if (!failed.empty()) throw std::runtime_error(failed);
}

std::string calibration_table(const Targets& tg, const Calibration& cal, const Simulations& sims, double wall,
                              const RunSetup& s) {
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
  row(tg.wst_packings > 1 ? "G_f (wedge splitting test, mean over the packings) [J/m^2]" : "G_f (wedge splitting test) [J/m^2]",
      tg.gf, cal.wst.gf);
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
  if (tg.gf.set && cal.wst.packings > 1) {
    const double n = cal.wst.packings;
    std::snprintf(b, sizeof b,
                  "\nWST at the parameters found, over %d packings: G_f %.5g +- %.3g J/m^2 (sd; s.e. of the mean %.3g), "
                  "sigma_NT %.5g +- %.3g Pa (sd)\n",
                  cal.wst.packings, cal.wst.gf, cal.wst.gf_sd, cal.wst.gf_sd / std::sqrt(n), cal.wst.sigma_nt, cal.wst.sigma_nt_sd);
    o << b;
  }
  const LocalParams& p = cal.params;
  o << "\ndeck lines (property values for one atom type):\n```\n";
  o << "fix fj1 all property/global flatjointYoungsModulus peratomtypepair 1 " << num(p.E) << "\n";
  o << "fix fj2 all property/global flatjointStiffnessRatio peratomtypepair 1 " << num(p.K) << "\n";
  if (tg.strength.set || tg.es_ratio.set) {
    o << "fix fj3 all property/global flatjointTensileStrength peratomtypepair 1 " << num(p.sigma0) << "\n";
    o << "fix fj4 all property/global flatjointCohesion peratomtypepair 1 " << num(s.cohesion) << "\n";
  }
  o << "fix fj7 all property/global flatjointInstallGap peratomtypepair 1 " << num(p.gap) << "\n";
  if (p.gI > 0) {
    o << "fix fj8 all property/global flatjointFractureEnergy peratomtypepair 1 " << num(p.gI) << "\n";
    o << "fix fj9 all property/global flatjointShearFractureEnergy peratomtypepair 1 " << num(s.gII_ratio * p.gI) << "\n";
    o << "fix fj10 all property/global flatjointSoftening peratomtypepair 1 1\n";
  }
  if (tg.strength.set || tg.es_ratio.set)
    o << "fix weibull all flatjoint/weibull seed " << s.seed << " m " << num(p.m) << " sigma0 " << num(p.sigma0)
      << " scatter tensile\n";
  o << "```\n";
  return o.str();
}

}  // namespace fj::post
