// fjpost readers: well-formed files read back exactly; malformed ones give file:line errors.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "readers.h"

using namespace fj::post;

namespace {
std::string write(const std::string& name, const std::string& body) {
  const std::string p = std::string(FJ_TEST_TMP) + "/" + name;
  std::ofstream(p) << body;
  return p;
}
const char* kDump =
    "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ENTRIES\n2\nITEM: BOX BOUNDS mm mm mm\n0 1\n0 2\n0 3\n"
    "ITEM: ENTRIES c_fjl[1] c_fjl[2] c_fjl[12]\n1 2 0\n1 3 2\n"
    "ITEM: TIMESTEP\n200\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS mm mm mm\n0 1\n0 2\n0 3\n"
    "ITEM: ENTRIES c_fjl[1] c_fjl[2] c_fjl[12]\n2 3 1.5e+00\n";

// Snapshots a reader yields before the end of its file.
int count_snapshots(DumpReader& r) {
  Snapshot s;
  int n = 0;
  while (r.next(s)) ++n;
  return n;
}
}  // namespace

TEST_CASE("series: title, metadata and columns") {
  const auto p = write("ok.txt", "# tension step grip_strain stress_Pa\n# @ligament_width 0.1\n1 1e-6 5e4\n2 2e-6 +1.0e5\n");
  const Series s = read_series(p);
  CHECK(s.kind == "tension");
  CHECK(s.rows() == 2);
  CHECK(s.column("stress_Pa")[1] == 1e5);
  CHECK(s.meta.at("ligament_width") == 0.1);
  CHECK(sniff(p) == "tension");
  CHECK_THROWS_WITH(s.column("gauge_strain"), Catch::Contains("missing column 'gauge_strain'"));
}

TEST_CASE("series: fix ave/time files give their columns and no kind") {
  const auto p = write("ave.txt", "# Time-averaged data for fix s\n# TimeStep v_strain v_stress\n100 1e-6 5e4\n200 2e-6 1e5\n");
  CHECK(sniff(p) == "ave/time");
  const Series s = read_series(p);
  CHECK(s.kind.empty());
  CHECK(s.names[0] == "step");
  CHECK(s.column("v_stress")[1] == 1e5);
  CHECK(s.column("stress")[1] == 1e5);  // LIGGGHTS' v_ prefix may be left out
}

TEST_CASE("series: malformed files name file and line") {
  CHECK_THROWS_WITH(read_series(write("e.txt", "")), Catch::Contains("empty file"));
  CHECK_THROWS_WITH(read_series(write("n.txt", "1 2 3\n")), Catch::Contains("n.txt:1: not a series table"));
  CHECK_THROWS_WITH(read_series(write("w.txt", "# tension step a b\n1 2 3\n2 3\n")),
                    Catch::Contains("w.txt:3: 2 values, the title (line 1) names 3"));
  CHECK_THROWS_WITH(read_series(write("s.txt", "# tension step a\n1 2\n3 4\n2 5\n")),
                    Catch::Contains("s.txt:4: step 2 does not follow step 3 (line 3)"));
  CHECK_THROWS_WITH(read_series(write("x.txt", "# tension step a\n1 abc\n")), Catch::Contains("x.txt:2: not a (finite) number"));
  CHECK_THROWS_WITH(read_series(write("nan.txt", "# tension step a\n1 nan\n2 3\n")), Catch::Contains("nan.txt:2: not a (finite) number"));
}

TEST_CASE("series: a half-written last line (live fix print file) is dropped with a warning") {
  const Series s = read_series(write("live.txt", "# tension step a b\n1 2 3\n2 3"));
  CHECK(s.rows() == 1);
  REQUIRE(s.warnings.size() == 1);
  CHECK_THAT(s.warnings[0], Catch::Contains("live.txt:3: last line incomplete; dropped"));
}

TEST_CASE("series: checkpoint segments join in memory, each up to the next one's start, as join_series.sh") {
  const std::string d = std::string(FJ_TEST_TMP) + "/segments";
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  const std::string base = d + "/wst_series.txt";
  std::ofstream(base) << "# @maxopen 1\n# wst step fh\n100 1\n200 2\n300 3\n";
  CHECK(read_series_segments(base).column("fh") == std::vector<double>{1, 2, 3});  // no segments: the file itself
  std::ofstream(d + "/wst_series_from_200.txt") << "# wst step fh\n300 30\n400 40\n500 50\n";  // stopped after the next checkpoint
  std::ofstream(d + "/wst_series_from_400.txt") << "# wst step fh\n500 5\n600 6\n";
  std::ofstream(d + "/wst_series_from_x.txt") << "not a segment\n";  // not STEM_from_DIGITS.txt: left alone
  const Series s = read_series_segments(base);
  CHECK(s.column("step") == std::vector<double>{100, 200, 300, 400, 500, 600});
  CHECK(s.column("fh") == std::vector<double>{1, 2, 30, 40, 5, 6});
  CHECK(s.meta.at("maxopen") == 1);
  CHECK(std::filesystem::exists(d + "/wst_series_from_200.txt"));  // nothing rewritten or removed
  std::ofstream(d + "/wst_series_from_600.txt") << "# wst step fh\n";  // a segment just started: no row yet
  CHECK(read_series_segments(base).rows() == 6);
  std::ofstream(d + "/wst_series_from_600.txt") << "# wst step fh other\n700 7 0\n";
  CHECK_THROWS_WITH(read_series_segments(base), Catch::Contains("wst_series_from_600.txt: its columns differ from those of"));
  std::filesystem::remove(d + "/wst_series_from_600.txt");
  std::ofstream(base) << "# @maxopen 1\n# wst step fh\n100 1\n";  // rows lost between step 100 and the checkpoint at 200
  CHECK_THROWS_WITH(read_series_segments(base), Catch::Contains("wst_series.txt: its rows end at step 100, before step 200"));
}

TEST_CASE("dump: snapshots stream one at a time with their columns") {
  DumpReader r(write("d.dump", kDump));
  Snapshot s;
  REQUIRE(r.next(s));
  CHECK(s.step == 100);
  CHECK(s.local);
  CHECK(s.rows == 2);
  CHECK(s.index("c_fjl[12]") == 2);
  CHECK(s.at(1, 2) == 2);
  CHECK(s.box[2][1] == 3);
  REQUIRE(r.next(s));
  CHECK(s.step == 200);
  CHECK(s.at(0, 2) == 1.5);
  CHECK_FALSE(r.next(s));
  CHECK(r.warnings().empty());
}

TEST_CASE("dump: a truncated last snapshot is skipped with a warning") {
  std::string body = kDump;
  body += "ITEM: TIMESTEP\n300\nITEM: NUMBER OF ENTRIES\n3\nITEM: BOX BOUNDS mm mm mm\n0 1\n0 2\n0 3\n"
          "ITEM: ENTRIES c_fjl[1] c_fjl[2] c_fjl[12]\n1 2 0\n1 3";
  DumpReader r(write("t.dump", body));
  CHECK(count_snapshots(r) == 2);
  REQUIRE(r.warnings().size() == 1);
  CHECK_THAT(r.warnings()[0], Catch::Contains("t.dump:22: last snapshot truncated"));
}

TEST_CASE("dump: a header or a row cut by the end of the file is a truncated snapshot") {
  for (const char* tail : {"ITEM: TIME", "ITEM: TIMESTEP\n300\nITEM: NUM", "ITEM: TIMESTEP\n300\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS mm mm mm\n0",
                           "ITEM: TIMESTEP\n300\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS mm mm mm\n0 1\n0 2\n0 3\nITEM: ENTRIES c_fjl[1] c_fjl[2] c_fjl[12]\n1 2 1"}) {
    DumpReader r(write("cut.dump", std::string(kDump) + tail));
    CHECK(count_snapshots(r) == 2);
    REQUIRE(r.warnings().size() == 1);
    CHECK_THAT(r.warnings()[0], Catch::Contains("cut.dump:22: last snapshot truncated"));
  }
}

TEST_CASE("dump: defects name file and line") {
  Snapshot s;
  {
    DumpReader r(write("e.dump", ""));
    CHECK_THROWS_WITH(r.next(s), Catch::Contains("empty file"));
  }
  {
    DumpReader r(write("n.dump", "# tension step a\n1 2\n"));
    CHECK_THROWS_WITH(r.next(s), Catch::Contains("n.dump:1: not a LIGGGHTS dump"));
  }
  {
    std::string body = kDump;
    body.replace(body.find("200"), 3, "050");
    DumpReader r(write("m.dump", body));
    REQUIRE(r.next(s));
    CHECK_THROWS_WITH(r.next(s), Catch::Contains("m.dump:13: time step 50 does not follow 100"));
  }
  {
    std::string body = kDump;
    body.replace(body.find("1 3 2"), 5, "1 3");
    body += "ITEM: TIMESTEP\n300\n";  // so that the short row is not the end of the file
    DumpReader r(write("c.dump", body));
    CHECK_THROWS_WITH(r.next(s), Catch::Contains("c.dump:11: 2 values, the header names 3 columns"));
  }
}
