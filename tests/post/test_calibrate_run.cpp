// fjcalibrate's simulations (post/lib/calibrate_run.h) without LIGGGHTS: the log replayed, torn
// lines run again, a log of another setup refused; jobs run as shell commands in their own
// directories (a stand-in copies a known tension series), answered from the log on a rerun,
// stopped by --max-simulations, and a failed one named with its directory; one run per folder
// (the --work lock, calibrate_lock.h).
#include <catch2/catch.hpp>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "calibrate_lock.h"
#include "calibrate_run.h"
#include "fnv1a.h"
#include "tmp_dir.h"

using namespace fj::post;
namespace fs = std::filesystem;

namespace {
std::string fresh_dir(const std::string& name) { return fresh_test_dir("calibrate_run_" + name); }

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

Job tension_job(double E) {
  Job j{Test::tension, {}};
  j.p.E = E;
  return j;
}

Measured measured(double E) {
  Measured m;
  m.E = E, m.nu = 0.2, m.strength = 8e6, m.es_ratio = 0.8, m.seconds = 1.5, m.ok = true;
  return m;
}

// A stand-in for LIGGGHTS: the bilinear tension series (E_ap 50 GPa, peak 8 MPa) as the deck's
// output, and the deck's last line in its screen.
std::string copy_bilinear(const Job&, const std::string& dir, bool) {
  return "cp '" + std::string(FJ_POST_DATA) + "/bilinear_series.txt' '" + dir + "/tension_series.txt' && echo 'TENSION: done' > '" +
         dir + "/screen'";
}
}  // namespace

TEST_CASE("calibrate run: file hash is the kernel's FNV-1a (fnv1a.h) of all the bytes, read in blocks", "[calibrate_run]") {
  const std::string d = fresh_dir("hash");
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes += static_cast<char>(i * 7 % 251);  // three 64 KiB blocks and a rest
  std::ofstream(d + "/big", std::ios::binary) << bytes;
  std::ofstream(d + "/empty");
  char hex[32];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fj::fnv1a(bytes.data(), bytes.size())));
  CHECK(file_hash(d + "/big") == hex);
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fj::kFnvBasis));
  CHECK(file_hash(d + "/empty") == hex);
  CHECK(file_hash("") == "-");
}

TEST_CASE("calibrate run: log keys name the test and the parameters to 10 digits", "[calibrate_run]") {
  Job j{Test::tension, {}};
  CHECK(SimulationLog::key(j) == "tension gap 0.0001 E 7.8e+10 K 2 sigma0 6000000 m inf");
  j.test = Test::probe, j.p.K = 1.0 / 3;
  CHECK(SimulationLog::key(j) == "probe gap 0.0001 E 7.8e+10 K 0.3333333333");
  Job w{Test::wst, {}};
  w.p.gI = 20;
  CHECK(SimulationLog::key(w) == "wst gap 0.0001 E 7.8e+10 K 2 sigma0 6000000 m inf gI 20");
  w.test = Test::tension;
  CHECK(SimulationLog::key(w) == "tension gap 0.0001 E 7.8e+10 K 2 sigma0 6000000 m inf gI 20");
}

TEST_CASE("calibrate run: the WST command passes the softening elements, the setup names the WST only when used",
          "[calibrate_run]") {
  RunSetup s;
  s.decks = "/src", s.liggghts = "/bin/liggghts-fj", s.specimen = "/d/spec.data", s.wst_specimens = {"/d/wst.data"};
  s.gII_ratio = 4, s.wst_rate = 0.01, s.wst_maxopen = 2e-4;
  Job w{Test::wst, {}};
  w.p.gI = 25, w.p.sigma0 = 7e6;
  const std::string c = simulation_command(s, w, "/w");
  CHECK(c.find("-var data '/d/wst.data' -var rate 0.01 -var maxopen 0.0002 -var gap 0.0001") != std::string::npos);
  CHECK(c.find("-var sigma0 7000000 -var m inf -var seed 15485863 -var gI 25 -var gII 100 -in '/src/examples/wst/in.wst'") !=
        std::string::npos);
  Job t{Test::tension, {}};
  CHECK(simulation_command(s, t, "/w").find("-var gI") == std::string::npos);  // brittle: as before
  t.p.gI = 25;
  CHECK(simulation_command(s, t, "/w").find("-var gI 25 -var gII 100 -in") != std::string::npos);
  s.tension_stop = 0.8;
  CHECK(simulation_command(s, t, "/w").find("-var gI 25 -var gII 100 -var stop 0.8 -in") != std::string::npos);
  CHECK(setup_text(s).find(" tension_stop 0.8") != std::string::npos);
  s.tension_stop = 0.3;
  RunSetup brittle;
  CHECK(setup_text(brittle).find("wst") == std::string::npos);
  CHECK(setup_text(brittle).find("gII_ratio") == std::string::npos);
  s.softening = true;
  CHECK(setup_text(s).find(" gII_ratio 4 wst_specimen ") != std::string::npos);
  CHECK(setup_text(s).find(" wst_rate 0.01 wst_maxopen 0.0002") != std::string::npos);
}

TEST_CASE("calibrate run: WSTs on several packings, each job on its prism, the first's key and setup as with one",
          "[calibrate_run]") {
  RunSetup s;
  s.decks = "/src", s.liggghts = "/bin/liggghts-fj", s.wst_specimens = {"/d/w7.data"};
  Job w{Test::wst, {}};
  w.p.gI = 20;
  const std::string one = setup_text(s), key0 = SimulationLog::key(w);
  CHECK(key0.find("packing") == std::string::npos);  // logs of one prism still answer
  s.wst_specimens = {"/d/w7.data", "/d/w11.data", "/d/w13.data"};
  CHECK(setup_text(s).rfind(one.substr(0, one.find(" wst_deck ")), 0) == 0);  // the first prism's hash first
  CHECK(setup_text(s) != one);                                                 // another set of prisms, another log
  for (int k = 0; k < 3; ++k) {
    w.packing = k;
    CHECK(simulation_command(s, w, "/w").find("-var data '" + s.wst_specimens[k] + "' -var rate") != std::string::npos);
    CHECK(SimulationLog::key(w) == (k == 0 ? key0 : key0 + " packing " + std::to_string(k)));
  }
  w.packing = 3;
  CHECK_THROWS_WITH(simulation_command(s, w, "/w"), Catch::Contains("WST packing 3: the setup has 3 WST prism(s)"));
}

TEST_CASE("calibrate run: the log is replayed, torn lines run again, another setup is refused", "[calibrate_run]") {
  const std::string log = fresh_dir("log") + "/calibration.log";
  {
    SimulationLog l(log, "cell abc");
    CHECK(l.size() == 0);
    l.add("k1", measured(1e9));
  }
  CHECK(slurp(log).rfind("# setup cell abc\nk1 | E 1000000000 nu ", 0) == 0);
  std::ofstream(log, std::ios::app) << "k2 | E 2e9 nu 0.2 strength";  // killed while writing
  {
    SimulationLog l(log, "cell abc");
    CHECK(l.size() == 1);
    REQUIRE(l.find("k1") != nullptr);
    CHECK(l.find("k1")->E == 1e9);
    CHECK(l.find("k1")->seconds == 1.5);
    CHECK(l.find("k2") == nullptr);
    l.add("k2", measured(2e9));  // on a line of its own, after the torn one
  }
  CHECK(SimulationLog(log, "cell abc").size() == 2);
  CHECK_THROWS_WITH(SimulationLog(log, "cell xyz"), Catch::Contains("was written for another setup (cell abc; now cell xyz)"));
  std::ofstream(log) << "not a log\n";
  CHECK_THROWS_WITH(SimulationLog(log, "cell abc"), Catch::Contains("has no '# setup' line"));
}

TEST_CASE("calibrate run: jobs run in their directories, once, a rerun answers from the log", "[calibrate_run]") {
  RunSetup s;
  s.work = fresh_dir("sims");
  s.jobs = 2;
  {
    Simulations sims(s, "setup 1", copy_bilinear);
    const auto r = sims({tension_job(1e9), tension_job(2e9), tension_job(1e9)});
    REQUIRE(r.size() == 3);
    CHECK(sims.ran == 2);  // the same job twice in one batch runs once
    for (const auto& m : r) {
      CHECK(m.ok);
      CHECK(m.E == Approx(5e10));
      CHECK(m.strength == Approx(8e6));
    }
    CHECK(fs::exists(s.work + "/sims/0000/job.txt"));
    CHECK(fs::exists(s.work + "/sims/0001/tension_series.txt"));
    CHECK_FALSE(fs::exists(s.work + "/sims/0002"));
  }
  Simulations again(s, "setup 1", [](const Job&, const std::string&, bool) { return std::string("exit 1"); });
  CHECK(again.logged() == 2);
  const auto r = again({tension_job(2e9)});
  CHECK(again.ran == 0);
  CHECK(again.cached == 1);
  CHECK(r[0].E == Approx(5e10));
}

namespace {
// A stand-in for in.tension with checkpoints (100 steps): the first run writes the bilinear
// series up to step 100, names the checkpoint, writes rows of the next segment that are wrong
// and ends with status 0 but no "TENSION: done" (as LIGGGHTS on SIGTERM); continued (-var resume
// 1), it writes the segment from step 100 again, right and whole, and the final line.
std::string checkpointing_bar(const Job&, const std::string& dir, bool resume) {
  const std::string data = "'" + std::string(FJ_POST_DATA) + "/bilinear_series.txt'";
  const std::string head = "awk 'NR == 1' " + data;
  if (!resume)
    return "cd '" + dir + "' && echo first > log && awk 'NR == 1 || $1 <= 100' " + data +
           " > tension_series.txt && echo 'variable ck equal 100' > checkpoint.in && (" + head +
           "; echo '101 0 1 1 999') > tension_series_from_100.txt && echo 'segment 1' > screen";
  return "cd '" + dir + "' && echo second > log && (" + head + "; awk '!/^#/ && $1 > 100' " + data +
         ") > tension_series_from_100.txt && (echo 'segment 2'; echo 'TENSION: done') >> screen";
}
}  // namespace

TEST_CASE("calibrate run: with checkpoints a stopped simulation continues in its directory, its segments joined",
          "[calibrate_run]") {
  RunSetup s;
  s.work = fresh_dir("checkpoint");
  s.checkpoint = 100;
  {
    Simulations first(s, "setup", checkpointing_bar);
    CHECK_THROWS_WITH(first({tension_job(1e9)}), Catch::Contains("LIGGGHTS ended in " + s.work +
                                                                 "/sims/0000 before the test did (no 'TENSION: done' in its screen)"));
    CHECK(first.logged() == 0);
  }
  Simulations again(s, "setup", checkpointing_bar);
  const auto r = again({tension_job(1e9)});
  CHECK(again.ran == 1);
  CHECK_FALSE(fs::exists(s.work + "/sims/0001"));  // continued where it stopped
  CHECK(r[0].E == Approx(5e10));                   // the segments joined: the bilinear series whole
  CHECK(r[0].strength == Approx(8e6));
  CHECK(slurp(s.work + "/sims/0000/screen") == "segment 1\nsegment 2\nTENSION: done\n");  // kept, then appended
  CHECK(slurp(s.work + "/sims/0000/log.1") == "first\n");                                // the stopped run's log kept
  CHECK(slurp(s.work + "/sims/0000/log") == "second\n");
  std::istringstream seg(slurp(s.work + "/sims/0000/segments.txt"));
  std::string w1, w2, w3;
  double t1, t2, t3;
  REQUIRE(seg >> w1 >> t1 >> w2 >> t2 >> w3 >> t3);
  CHECK((w1 == "start" && w2 == "end" && w3 == "start"));
  CHECK(t2 >= t1);
  CHECK(t3 >= t2);
  CHECK(r[0].seconds >= t2 - t1);  // the stopped segment counted
  // without checkpoints (another setup) nothing is continued: a new directory, the test whole again
  RunSetup plain = s;
  plain.checkpoint = 0;
  plain.work = fresh_dir("no_checkpoint");
  fs::create_directories(plain.work + "/sims/0000");
  fs::copy(s.work + "/sims/0000", plain.work + "/sims/0000", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  Simulations none(plain, "setup", copy_bilinear);
  CHECK(none({tension_job(1e9)})[0].ok);
  CHECK(fs::exists(plain.work + "/sims/0001/tension_series.txt"));
  CHECK_THROWS_AS(simulation_command(plain, tension_job(1e9), "/w", true), std::invalid_argument);
}

TEST_CASE("calibrate run: only a stopped run of the same key and command continues, an earlier segment's last line does not count",
          "[calibrate_run]") {
  RunSetup s;
  s.work = fresh_dir("checkpoint_guards");
  s.checkpoint = 100;
  const auto stopped_dir = [&](int n, const std::string& key, const std::string& cmd) {
    char b[16];
    std::snprintf(b, sizeof b, "%04d", n);
    const std::string d = s.work + "/sims/" + b;
    fs::create_directories(d);
    std::ofstream(d + "/job.txt") << key << "\n" << cmd << "\n";
    std::ofstream(d + "/checkpoint.in") << "variable ck equal 100\n";
    return d;
  };
  const Job j = tension_job(1e9);
  stopped_dir(0, SimulationLog::key(tension_job(2e9)), checkpointing_bar(j, s.work + "/sims/0000", false));  // another key
  stopped_dir(1, SimulationLog::key(j), "another command");                                                  // another command
  Simulations sims(s, "setup", checkpointing_bar);
  CHECK_THROWS_WITH(sims({j}), Catch::Contains(s.work + "/sims/0002 before the test did"));  // a new directory, run from the start
  // a segment that printed the last line but was not logged (its result unreadable), then continued
  // and ended by a signal: the first segment's line does not make the second finished
  RunSetup g;
  g.work = fresh_dir("checkpoint_done_before");
  g.checkpoint = 100;
  const std::string d = g.work + "/sims/0000";
  fs::create_directories(d);
  std::ofstream(d + "/job.txt") << SimulationLog::key(j) << "\nfalse\n";  // the command `cut` below gives
  std::ofstream(d + "/checkpoint.in") << "variable ck equal 100\n";
  std::ofstream(d + "/screen") << "TENSION: done\n";
  Simulations cut(g, "setup", [](const Job&, const std::string& dir, bool resume) {
    return std::string(resume ? "echo 'segment 2' >> '" + dir + "/screen'" : "false");
  });
  CHECK_THROWS_WITH(cut({j}), Catch::Contains("LIGGGHTS ended in " + d + " before the test did"));
}

TEST_CASE("calibrate run: checkpoints reach the tension and WST commands and the setup", "[calibrate_run]") {
  RunSetup s;
  s.decks = "/src", s.liggghts = "/bin/liggghts-fj", s.specimen = "/d/spec.data", s.wst_specimens = {"/d/w.data"};
  const std::string plain = simulation_command(s, tension_job(1e9), "/w");
  const std::string setup = setup_text(s);
  s.checkpoint = 5000;
  CHECK(setup_text(s) == setup + " checkpoint 5000");
  CHECK(simulation_command(s, tension_job(1e9), "/w").find("-var checkpoint 5000 -in '/src/examples/tension/in.tension' > screen 2>&1") !=
        std::string::npos);
  const std::string resumed = simulation_command(s, tension_job(1e9), "/w", true);
  CHECK(resumed.find("-var checkpoint 5000 -var resume 1 -in '/src/examples/tension/in.tension' >> screen 2>&1") != std::string::npos);
  Job w{Test::wst, {}};
  CHECK(simulation_command(s, w, "/w").find("-var checkpoint 5000 -in '/src/examples/wst/in.wst'") != std::string::npos);
  CHECK(plain.find("checkpoint") == std::string::npos);  // none: the command as before
  CHECK(simulation_command(s, {Test::compression, {}}, "/w").find("checkpoint") == std::string::npos);
}

TEST_CASE("calibrate run: --max-simulations stops, a failed simulation is named and not logged", "[calibrate_run]") {
  RunSetup s;
  s.work = fresh_dir("stop");
  s.max_new = 1;
  Simulations sims(s, "setup", copy_bilinear);
  CHECK_THROWS_AS(sims({tension_job(1e9), tension_job(2e9)}), Interrupted);
  CHECK(sims.ran == 1);
  RunSetup f;
  f.work = fresh_dir("fail");
  Simulations failing(f, "setup", [](const Job&, const std::string&, bool) { return std::string("exit 3"); });
  CHECK_THROWS_WITH(failing({tension_job(1e9)}), Catch::Contains("LIGGGHTS stopped in " + f.work + "/sims/0000"));
  CHECK(failing.logged() == 0);
  Simulations no_series(f, "setup", [](const Job&, const std::string& d, bool) { return "echo 'TENSION: done' > '" + d + "/screen'"; });
  CHECK_THROWS_WITH(no_series({tension_job(1e9)}), Catch::Contains("tension_series.txt: cannot open"));
  // status 0 without the deck's last line (LIGGGHTS ended by SIGTERM): not finished, not logged
  Simulations cut(f, "setup", [](const Job&, const std::string& d, bool) {
    return "cp '" + std::string(FJ_POST_DATA) + "/bilinear_series.txt' '" + d + "/tension_series.txt'";
  });
  CHECK_THROWS_WITH(cut({tension_job(1e9)}), Catch::Contains("before the test did (no 'TENSION: done' in its screen): not logged"));
  CHECK(cut.logged() == 0);
}

TEST_CASE("calibrate run: the command runs the deck of the test with the job's parameters", "[calibrate_run]") {
  RunSetup s;
  s.decks = "/src", s.liggghts = "/bin/liggghts-fj", s.specimen = "/d/spec.data", s.cell = "/d/cell.data", s.np = 2;
  const std::string t = simulation_command(s, tension_job(1e9), "/w/sims/0000");
  CHECK(t.rfind("cd '/w/sims/0000' && mpirun -np 2 '/bin/liggghts-fj' -log log -echo none -var common '/src/examples/common'", 0) == 0);
  CHECK(t.find("-var fjE 1000000000 -var fjK 2") != std::string::npos);
  CHECK(t.find("-var m inf -var seed 15485863 -in '/src/examples/tension/in.tension' > screen 2>&1") != std::string::npos);
  const std::string c = simulation_command(s, {Test::compression, {}}, "/w");
  CHECK(c.find("-var data '/d/cell.data' -var gap 0.0001 -var E1 7.8e+10 -var K1 2 -var eps -1e-05") != std::string::npos);
}

TEST_CASE("calibrate run: the table says what was reached and gives the deck lines", "[calibrate_run]") {
  RunSetup s;
  s.work = fresh_dir("table");
  Simulations sims(s, "setup");
  Targets tg;
  tg.E.set = true, tg.E.value = 5e10, tg.E.tol = 0.01, tg.elastic = Test::tension;
  Calibration cal;
  cal.tension = measured(5.01e10);
  cal.all_reached = true;
  cal.params.E = 9e10;
  const std::string t = calibration_table(tg, cal, sims, 3.0, s);
  CHECK(t.find("| E_ap (tension) [Pa] | 5e+10 | 5.01e+10 | +0.20 % | 1 % | yes |") != std::string::npos);
  CHECK(t.find("all targets reached\n") != std::string::npos);
  CHECK(t.find("fix fj1 all property/global flatjointYoungsModulus peratomtypepair 1 9e+10\n") != std::string::npos);
}

TEST_CASE("calibrate run: one run at a time per folder, the second is told the holder's PID, a simulation keeps no lock",
          "[calibrate_run]") {
  const std::string d = fresh_dir("lock");
  const std::string pid = std::to_string(getpid());
  std::optional<WorkLock> first;
  first.emplace(d);
  CHECK(slurp(WorkLock::path(d)) == pid + "\n");
  try {
    const WorkLock second(d);  // another open file description: refused like another process
    FAIL("a second lock on the same folder was granted");
  } catch (const WorkBusy& e) {
    CHECK(e.holder == getpid());
    CHECK(std::string(e.what()) == "--work " + d + ": in use by fjcalibrate PID " + pid + ", which holds " + d +
                                       "/fjcalibrate.lock; wait for it to end or give another --work (nothing done)");
  }
  // a simulation started while locked (the supervisor forked, its shell exec'd) keeps no copy of the
  // lock: released by its holder, the folder can be locked again while the simulation still runs
  const pid_t sim = start_group("touch '" + d + "/started' && sleep 5");
  REQUIRE(sim > 0);
  for (int i = 0; i < 500 && !fs::exists(d + "/started"); ++i) usleep(10000);  // the shell runs: the supervisor closed its copy
  REQUIRE(fs::exists(d + "/started"));
  first.reset();
  CHECK_NOTHROW(first.emplace(d));
  kill(-sim, SIGKILL);
  wait_group(sim);
  first.reset();
  const WorkLock again(d);
  CHECK(slurp(WorkLock::path(d)) == pid + "\n");
}

TEST_CASE("calibrate run: --work a file, or under one, is named, a new or existing directory is not", "[calibrate_run]") {
  const std::string d = fresh_dir("work_file");
  std::ofstream(d + "/file") << "x";
  CHECK(work_folder_problem(d + "/file") == "--work " + d + "/file: a regular file, not a directory (allowed: a directory, new or of an earlier run)");
  CHECK(work_folder_problem(d + "/file/sub") == "--work " + d + "/file/sub: " + d + "/file is a regular file, so no directory can be made under it");
  CHECK(work_folder_problem(d).empty());
  CHECK(work_folder_problem(d + "/new/deeper").empty());
}
