// post/lib under faults (issue 14): whole-file writes on a full disk, PLplot's aborted operations,
// whole last rows with non-finite values, overlong lines, simulation-log lines without values.
#include <catch2/catch.hpp>
#include <plplot/plplot.h>
#include <sys/resource.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "calibrate.h"
#include "output.h"
#include "plot.h"
#include "readers.h"

using namespace fj::post;
namespace fs = std::filesystem;

namespace {
std::string tmp(const std::string& name) {
  const std::string dir = std::string(FJ_POST_FAULTS_TMP);
  fs::create_directories(dir);
  return dir + "/" + name;
}
std::string write(const std::string& name, const std::string& body) {
  const std::string p = tmp(name);
  std::ofstream(p) << body;
  return p;
}
bool nothing_at(const std::string& p) { return !fs::exists(p) && !fs::exists(p + ".part"); }

// A file-size limit for this process, as on a full disk, lifted at the end of the scope.
struct FileSizeLimit {
  rlimit old{};
  explicit FileSizeLimit(rlim_t bytes) {
    ignore_file_size_signal();
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit r = old;
    r.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &r);
  }
  ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &old); }
};

const char* kHeader =
    "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ENTRIES\n2\nITEM: BOX BOUNDS mm mm mm\n0 1\n0 2\n0 3\n"
    "ITEM: ENTRIES c_fjl[1] c_fjl[2] c_fjl[12]\n";
}  // namespace

TEST_CASE("a write cut by a full disk leaves neither the file nor its .part", "[faults]") {
  const std::string p = tmp("full.txt");
  std::remove(p.c_str());
  {
    FileSizeLimit limit(4096);
    CHECK_THROWS_WITH(write_file(p, std::string(10000, 'x')), Catch::Contains("full.txt: cannot write (File too large)"));
  }
  CHECK(nothing_at(p));
  write_file(p, std::string(10000, 'y'));  // without the limit: whole
  CHECK(fs::file_size(p) == 10000);
}

TEST_CASE("WholeFile: an uncommitted file is removed, a committed one replaces the old", "[faults]") {
  const std::string p = write("replace.txt", "old\n");
  {
    WholeFile f(p);
    f.print("%s %d\n", "new", 1);
  }  // an exception on the way out: never committed
  CHECK(nothing_at(p + ".part"));
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  CHECK(line == "old");
  WholeFile f(p);
  f.print("%s %d\n", "new", 1);
  f.commit();
  std::ifstream again(p);
  std::getline(again, line);
  CHECK(line == "new 1");
}

TEST_CASE("PLplot's aborted operation is an error, and no PNG is left", "[faults]") {
  const std::string p = tmp("aborted.png");
  std::remove(p.c_str());
  CHECK_THROWS_WITH(render_png(p, [] { plenv(1, 1, 0, 1, 0, 0); }),
                    Catch::Contains("aborted.png: cannot write (PLplot aborted: plenv: Invalid xmin and xmax arguments"));
  CHECK(nothing_at(p));
  render_png(p, [] { plenv(0, 1, 0, 1, 0, 0); });  // the next session is clean
  CHECK(png_problem(p).empty());
}

TEST_CASE("a PNG cut by a full disk is refused", "[faults]") {
  const std::string p = tmp("cut.png");
  std::remove(p.c_str());
  {
    FileSizeLimit limit(2048);
    CHECK_THROWS_WITH(plot_png(p, {{{0, 1, 2}, {0, 1, 4}, "", false, false}}, "x", "y", "t"),
                      Catch::Contains("cut.png: cannot write (the PNG is cut short"));
  }
  CHECK(nothing_at(p));
}

TEST_CASE("constant data is plotted with a padded range", "[faults]") {
  const std::string p = tmp("flat.png");
  plot_png(p, {{{1, 1, 1}, {2, 2, 2}, "", false, false}}, "x", "y", "flat");
  CHECK(png_problem(p).empty());
}

TEST_CASE("dump: a whole last row with nan is an error with file:line and column", "[faults]") {
  Snapshot s;
  DumpReader r(write("nan.dump", std::string(kHeader) + "1 2 0\n1 3 nan\n"));
  CHECK_THROWS_WITH(r.next(s), Catch::Contains("nan.dump:11: column 3 (c_fjl[12]): 'nan' is not a finite number (the last line, but whole"));
  DumpReader cut(write("nan_cut.dump", std::string(kHeader) + "1 2 0\n1 3 na"));
  CHECK_FALSE(cut.next(s));  // without its newline: cut off, skipped with a warning
  REQUIRE(cut.warnings().size() == 1);
}

TEST_CASE("dump: the only snapshot cut is named as such, with the kind of dump", "[faults]") {
  std::vector<std::string> w;
  CHECK_THROWS_WITH(pick_snapshot(write("only.dump", std::string(kHeader) + "1 2 0\n1 3"), -1, w),
                    Catch::Contains("only.dump: a bond (local) dump whose only snapshot is truncated: ") &&
                        Catch::Contains("only.dump:11: row 2 has no newline"));
  CHECK_THROWS_WITH(pick_snapshot(write("steps.dump", std::string(kHeader) + "1 2 0\n1 3 1\n"), 7, w),
                    Catch::Contains("steps.dump: no complete snapshot at step 7"));
}

TEST_CASE("series: a non-finite value names its column", "[faults]") {
  CHECK_THROWS_WITH(read_series(write("inf.txt", "# tension step a b\n1 2 3\n2 inf 4\n")),
                    Catch::Contains("inf.txt:3: not a (finite) number: column 2 (a): 'inf' is not a finite number"));
}

TEST_CASE("a line longer than 1 MiB is refused with file:line", "[faults]") {
  const std::string p = write("long.txt", "# tension step a\n1 2\n" + std::string(kMaxLineBytes + 1, '7'));
  CHECK_THROWS_WITH(read_series(p), Catch::Contains("long.txt:3: line longer than 1048576 bytes"));
  const std::string ok = write("max.txt", "# t\n" + std::string(kMaxLineBytes, ' ') + "\n");
  LineReader r(ok);
  const char *b, *e;
  REQUIRE(r.next(b, e));
  REQUIRE(r.next(b, e));
  CHECK(static_cast<size_t>(e - b) == kMaxLineBytes);
}

TEST_CASE("plain tables: rows with file:line, a cut last line dropped", "[faults]") {
  std::vector<std::string> w;
  int rows = 0;
  read_rows(write("rows.txt", "# x y\n1,2\n\n3 4\n5 6."), [&](const std::vector<double>& v, long) { rows += v.size() == 2; }, w);
  CHECK(rows == 3);
  CHECK_THROWS_WITH(read_rows(write("bad.txt", "1 2\n3 nan\n4 5\n"), [](const std::vector<double>&, long) {}, w),
                    Catch::Contains("bad.txt:2: column 2: 'nan' is not a finite number"));
  read_rows(write("torn.txt", "1 2\n3 4e"), [](const std::vector<double>&, long) {}, w);
  CHECK_THAT(w.back(), Catch::Contains("torn.txt:2: last line incomplete; dropped"));
}

TEST_CASE("simulation log: a line without values is not resumed from", "[faults]") {
  std::string key, why;
  Measured m;
  CHECK_FALSE(parse_log_line("probe gap 0.0001 E 7.8e+10 K 2 | end", key, m, &why));
  CHECK(why == "no value of E");
  CHECK_FALSE(parse_log_line("probe gap 0.0001 E 7.8e+10 K 2 | E 5e10 nu 0.2 strength nan es_ratio nan end", key, m, &why));
  CHECK(why == "no value of seconds");
  CHECK_FALSE(parse_log_line("probe gap 0.0001 E 7.8e+10 K 2 | E nan nu nan strength nan es_ratio nan seconds 1 end", key, m, &why));
  CHECK_THAT(why, Catch::Contains("E nan is not a finite result"));
  CHECK(parse_log_line("probe gap 0.0001 E 7.8e+10 K 2 | E 5e10 nu 0.2 strength nan es_ratio nan seconds 1 end", key, m, &why));
  CHECK(why.empty());
}
