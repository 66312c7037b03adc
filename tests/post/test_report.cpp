// fjpost's reports (post/lib/report.h, reports.h): the table and the JSON of a report, the JSON
// values parsed back, the analyses of whole inputs, bond dumps of another compute ID, the crack
// growth collection parsed back, the spheres' sizes for ParaView, and docs/fjpost.md against -h.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <nlohmann/json.hpp>
#include <cstdio>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include "report.h"
#include "reports.h"
#include "tmp_dir.h"

using namespace fj::post;
namespace fs = std::filesystem;

namespace {
// An output directory fjpost makes: not there yet, in a fresh parent.
std::string fresh_dir(const std::string& name) { return fresh_test_dir("report_" + name) + "/out"; }

Report example() {
  Report r{"a \"quoted\" file.txt", "tension", {}, {}};
  r.add("E_ap_Pa", 5e10);
  r.add("ratio", 0.123456789);
  r.add("E_s_over_E_ap", std::nan(""));
  r.count("points", 42);
  r.notes.push_back("a note");
  return r;
}
}  // namespace

TEST_CASE("report table: key column 34 wide, 6 digits, counts whole, null for non-finite", "[report]") {
  const std::string t = table_text({example()}, {"out/x.csv"});
  CHECK(t == "fjpost: a \"quoted\" file.txt: recognised: tension series\n"
             "  E_ap_Pa                            5e+10\n"
             "  ratio                              0.123457\n"
             "  E_s_over_E_ap                      null\n"
             "  points                             42\n"
             "  # a note\n"
             "fjpost: wrote out/x.csv\n");
}

TEST_CASE("report JSON: keys in report order, values as the table prints them, parsed back", "[report]") {
  const auto j = nlohmann::ordered_json::parse(json_text({example()}, {"out/x.csv"}));
  const auto& r = j.at("results").at(0);
  CHECK(r.at("file") == "a \"quoted\" file.txt");
  CHECK(r.at("kind") == "tension");
  CHECK(r.at("E_ap_Pa").get<double>() == 5e10);
  CHECK(r.at("ratio").get<double>() == 0.123457);  // rounded to 6 digits, as in the table
  CHECK(r.at("E_s_over_E_ap").is_null());
  CHECK(r.at("points").is_number_integer());
  CHECK(r.at("points").get<long>() == 42);
  CHECK(r.at("notes") == std::vector<std::string>{"a note"});
  CHECK(j.at("written") == std::vector<std::string>{"out/x.csv"});
  std::vector<std::string> keys;
  for (const auto& [k, v] : r.items()) keys.push_back(k);
  CHECK(keys == std::vector<std::string>{"file", "kind", "E_ap_Pa", "ratio", "E_s_over_E_ap", "points", "notes"});
}

TEST_CASE("report JSON: a file name that is not UTF-8 is replaced, not an exception", "[report]") {
  Report r{std::string("bad\xff.txt"), "wst", {}, {}};
  CHECK_NOTHROW(nlohmann::json::parse(json_text({r}, {})));
}

TEST_CASE("report: the bilinear tension series gives E_ap 50 GPa in the parsed JSON", "[report]") {
  std::vector<std::string> written;
  Outputs out(fresh_dir("bilinear"), written);
  PostOptions o;
  o.inputs = {std::string(FJ_POST_DATA) + "/bilinear_series.txt"};
  o.no_png = true;
  const auto reps = analyse_inputs(o, out, [](const std::string&) {});
  const auto j = nlohmann::json::parse(json_text(reps, written));
  CHECK(j["results"][0]["kind"] == "tension");
  CHECK(j["results"][0]["E_ap_Pa"].get<double>() == 5e10);
  CHECK(j["results"][0]["strength_Pa"].get<double>() == 8e6);
  CHECK(j["written"].size() == 1);  // stress_strain.csv
  CHECK(fs::exists(out.dir() + "/stress_strain.csv"));
}

TEST_CASE("report: bond columns of another compute ID with --compute-id, else named as missing", "[report]") {
  const std::string d = fresh_test_dir("report_bonds_id");
  const std::string dump = d + "/bd.dump";
  std::string head = "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ENTRIES\n2\nITEM: BOX BOUNDS mm mm mm\n0 1\n0 1\n0 1\nITEM: ENTRIES";
  for (int k = 1; k <= 19; ++k) head += " c_bd[" + std::to_string(k) + "]";
  std::ofstream(dump) << head << "\n"
                      << "1 2 0 0 0.5 0 0 1 16 0 0 0 -1 -1 6e6 3e7 1e-3 0 0\n"
                      << "1 3 0 0 0.5 0 0 1 0 12 4 2 40 60 6e6 3e7 1e-3 0 0\n";
  std::vector<std::string> written;
  PostOptions o;
  {
    Outputs out(d + "/default", written);
    CHECK_THROWS_WITH(bonds(dump, o, out), Catch::Contains("bd.dump:1: missing column c_fjl[3]"));
  }
  o.compute_id = "bd";
  Outputs out(d + "/bd", written);
  const Report r = bonds(dump, o, out);
  CHECK(r.text("bonds") == "2");
  CHECK(r.text("broken") == "1");
  CHECK(r.text("element_failures_tension") == "12");
  CHECK(r.text("snapshot_step") == "5");
}

// fjpost's bond report (no PNG) of `dump` into DIR/out; the text of its crack_growth.pvd.
std::string crack_growth_of(const std::string& dump, const std::string& dir, std::vector<std::string>& written) {
  PostOptions o;
  o.no_png = true;
  Outputs out(dir + "/out", written);
  bonds(dump, o, out);
  std::ifstream pvd(out.dir() + "/crack_growth.pvd");
  return std::string((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
}

TEST_CASE("report: crack_growth.pvd lists a frame per first-failure step with its file, each frame the bonds failed by then", "[report]") {
  const std::string d = fresh_test_dir("report_growth");
  const std::string dump = d + "/bd.dump";
  // five bonds: first failures at steps 100, 100, 250, none, 400
  std::string head = "ITEM: TIMESTEP\n500\nITEM: NUMBER OF ENTRIES\n5\nITEM: BOX BOUNDS mm mm mm\n0 1\n0 1\n0 1\nITEM: ENTRIES";
  for (int k = 1; k <= 13; ++k) head += " c_fjl[" + std::to_string(k) + "]";
  std::ofstream(dump) << head << "\n"
                      << "1 2 0.1 0 0.5 0 0 1 0 16 0 2 100\n"
                      << "2 3 0.2 0 0.5 0 0 1 0 16 0 2 100\n"
                      << "3 4 0.3 0 0.5 0 0 1 8 4 4 1 250\n"
                      << "4 5 0.4 0 0.5 0 0 1 16 0 0 0 -1\n"
                      << "5 6 0.5 0 0.5 0 0 1 8 8 0 1 400\n";
  std::vector<std::string> written;
  const std::string text = crack_growth_of(dump, d, written);
  const std::string outdir = d + "/out";
  const std::regex entry("<DataSet timestep=\"([0-9]+)\" group=\"\" part=\"0\" file=\"([^\"]+)\"/>");
  std::vector<long> steps;
  std::vector<int> points;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it) {
    steps.push_back(std::stol((*it)[1]));
    std::ifstream vtp(outdir + "/" + (*it)[2].str());
    REQUIRE(vtp.good());
    const std::string body((std::istreambuf_iterator<char>(vtp)), std::istreambuf_iterator<char>());
    std::smatch n;
    REQUIRE(std::regex_search(body, n, std::regex("NumberOfPoints=\"([0-9]+)\"")));
    points.push_back(std::stoi(n[1]));
  }
  CHECK(text.rfind("<VTKFile type=\"Collection\"", 30) != std::string::npos);
  CHECK(steps == std::vector<long>{100, 250, 400});
  CHECK(points == std::vector<int>{2, 3, 4});
  CHECK(written.back() == outdir + "/crack_growth.pvd");  // the collection after its frames
}

TEST_CASE("report: crack growth of many failure steps thinned to kGrowthFrames frames, the first and last kept", "[report]") {
  const std::string d = fresh_test_dir("report_growth_many");
  const std::string dump = d + "/bd.dump";
  const int n = 3 * static_cast<int>(kGrowthFrames) + 1;
  std::ofstream f(dump);
  f << "ITEM: TIMESTEP\n9000\nITEM: NUMBER OF ENTRIES\n" << n << "\nITEM: BOX BOUNDS mm mm mm\n0 1\n0 1\n0 1\nITEM: ENTRIES";
  for (int k = 1; k <= 13; ++k) f << " c_fjl[" << k << "]";
  f << "\n";
  for (int i = 0; i < n; ++i) f << i + 1 << " " << i + 2 << " 0.5 0.5 0.5 0 0 1 0 16 0 2 " << 10 * (i + 1) << "\n";
  f.close();
  std::vector<std::string> written;
  const std::string text = crack_growth_of(dump, d, written);
  const std::regex entry("timestep=\"([0-9]+)\"");
  std::vector<long> steps;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it)
    steps.push_back(std::stol((*it)[1]));
  REQUIRE(steps.size() == kGrowthFrames);
  CHECK(steps.front() == 10);
  CHECK(steps.back() == 10L * n);
  CHECK(std::is_sorted(steps.begin(), steps.end()));
}

namespace {
std::string file_text(const std::string& path) {
  std::ifstream f(path);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}
// What a command prints on stdout.
std::string command_output(const std::string& command) {
  std::string text;
  FILE* p = popen(command.c_str(), "r");
  REQUIRE(p != nullptr);
  char b[4096];
  for (size_t n; (n = std::fread(b, 1, sizeof b, p)) > 0;) text.append(b, n);
  pclose(p);
  return text;
}
// Each option of a text and its choices ("a|b|c" or CLI11's "{a,b,c}" written as "a|b|c"; "" without).
std::map<std::string, std::string> options_in(const std::string& text, const std::regex& pattern) {
  std::map<std::string, std::string> o;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it) {
    std::string choices = (*it)[2];
    std::replace(choices.begin(), choices.end(), ',', '|');
    o[(*it)[1]] = choices;
  }
  return o;
}
}  // namespace

TEST_CASE("docs/fjpost.md: the synopsis has the options and choices of fjpost -h, each in the options table", "[report]") {
  const std::string help = command_output(std::string("'") + FJ_FJPOST + "' -h");
  const std::string doc = file_text(std::string(FJ_DOCS) + "/fjpost.md");
  const size_t a = doc.find("```\n"), b = doc.find("```", a + 4);
  REQUIRE(b != std::string::npos);
  const std::string synopsis = doc.substr(a, b - a);
  // -h: "  --kind TEXT:{tension,cyclic,...}"; the synopsis: "[--kind tension|cyclic|...]" (a value in
  // capitals or digits is a placeholder, not a choice)
  auto from_help = options_in(help, std::regex("\n +(--[a-zA-Z0-9-]+|-h,--help)(?: [A-Z]+:\\{([^}]*)\\})?"));
  from_help.erase("-h,--help");
  const auto from_doc = options_in(synopsis, std::regex("\\[?(--[a-zA-Z0-9-]+)(?: ([a-z]+(?:\\|[a-z]+)+))?"));
  REQUIRE(from_help.size() > 20);
  CHECK(from_doc == from_help);
  const size_t t0 = doc.find("## Options"), t1 = doc.find("\n## ", t0 + 4);
  const std::string table = doc.substr(t0, t1 - t0);
  for (const auto& [option, choices] : from_help) {
    INFO(option);
    CHECK(std::regex_search(table, std::regex("`" + option + "`")));
  }
}

TEST_CASE("report: spheres.vtp sizes the spheres for ParaView: diameter_m (a Glyph sphere of radius 0.5) is twice radius_m", "[report]") {
  std::vector<std::string> written;
  Outputs out(fresh_dir("spheres_size"), written);
  PostOptions o;
  o.no_png = true;
  const std::string dump = std::string(FJ_POST_DATA) + "/shock_atoms.dump";
  o.inputs = {dump};
  atoms(dump, o, out);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((out.dir() + "/spheres.vtp").c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  vtkDataArray* r = pd->GetPointData()->GetArray("radius_m");
  vtkDataArray* d = pd->GetPointData()->GetArray("diameter_m");
  REQUIRE(r != nullptr);
  REQUIRE(d != nullptr);
  REQUIRE(pd->GetNumberOfPoints() == 3);
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
    CHECK(r->GetTuple1(i) > 0);
    CHECK(d->GetTuple1(i) == 2 * r->GetTuple1(i));
  }
}
