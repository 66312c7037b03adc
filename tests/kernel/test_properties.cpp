// The one property table (src/kernel/properties.cpp) against its checks, the defaults and the
// reference in docs/cohesion_flatjoint.md.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "flatjoint.h"

using namespace fj;

namespace {

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \t");
  const auto b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream s(row);
  std::string c;
  std::getline(s, c, '|');  // before the first bar
  while (std::getline(s, c, '|')) out.push_back(trim(c));
  if (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

std::string unquote(std::string s) {
  if (s.size() >= 2 && s.front() == '`' && s.back() == '`') return s.substr(1, s.size() - 2);
  return s;
}

// Every row of every table of the docs whose first cell is a `flatjoint...` name: column -> cell.
std::map<std::string, std::map<std::string, std::string>> documented_properties() {
  std::ifstream in(FJ_DOCS_DIR "/cohesion_flatjoint.md");
  REQUIRE(in.good());
  std::map<std::string, std::map<std::string, std::string>> rows;
  std::vector<std::string> header;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      header.clear();
      continue;
    }
    const std::vector<std::string> c = cells(line);
    if (header.empty()) {
      header = c;
      continue;
    }
    const std::string name = unquote(c.empty() ? "" : c[0]);
    if (name.rfind("flatjoint", 0) != 0) continue;
    for (size_t k = 0; k < c.size() && k < header.size(); ++k) rows[name][header[k]] = c[k];
  }
  return rows;
}

}  // namespace

TEST_CASE("property table: every row is documented with its unit, default and allowed range", "[properties]") {
  const auto docs = documented_properties();
  for (const PropertySpec& s : properties()) {
    INFO(s.name);
    REQUIRE(docs.count(s.name) == 1);
    const auto& row = docs.at(s.name);
    CHECK(row.at("unit") == s.unit);
    CHECK(row.at("default") == default_text(s));
    CHECK(row.at("allowed") == allowed_text(s));
  }
  for (const auto& d : docs) {
    INFO(d.first);
    CHECK(find_property(d.first) != nullptr);  // no documented property the code does not know
  }
}

TEST_CASE("property table: defaults are the values used when a property is absent", "[properties]") {
  const Material m;
  const Settings s;
  for (const PropertySpec& p : properties()) {
    INFO(p.name);
    if (p.field && !p.required) CHECK(m.*(p.field) == p.fallback);
  }
  CHECK(default_text(*find_property("flatjointElements")) == std::to_string(s.rings) + " " + std::to_string(s.sectors));
  CHECK(find_property("flatjointTimestepFraction")->fallback == s.timestep_fraction);
  CHECK((find_property("flatjointExactSums")->fallback == 1) == s.exact_sums);
}

TEST_CASE("property checks name the property, the value and the allowed range", "[properties]") {
  Material m;
  m.emod = 1e9;
  m.kratio = 2;
  CHECK(check(m).empty());
  m.friction_angle = 90;
  CHECK(check(m) == "flatjointFrictionAngle 90: allowed [0, 90) degrees");
  m.friction_angle = 10;
  m.emod = -1;
  CHECK(check(m) == "flatjointYoungsModulus -1: must be > 0");
  m.emod = 1e9;
  m.tensile = std::numeric_limits<double>::quiet_NaN();
  CHECK(check(m) == "flatjointTensileStrength nan: must be >= 0");
  Settings s;
  CHECK(apply_setting(*find_property("flatjointExactSums"), {2}, s) == "flatjointExactSums 2: allowed 0 or 1");
  CHECK(apply_setting(*find_property("flatjointExactSums"), {0}, s).empty());
  CHECK_FALSE(s.exact_sums);
  CHECK(apply_setting(*find_property("flatjointTimestepFraction"), {5}, s) ==
        "flatjointTimestepFraction 5: allowed (0, 4]");
  CHECK(apply_setting(*find_property("flatjointElements"), {9, 1}, s) == "flatjointElements: fj_nr 9: allowed 1..8");
  CHECK(apply_setting(*find_property("flatjointElements"), {1, 2, 3}, s) ==
        "flatjointElements: 2 values expected (3 given)");
  CHECK(apply_setting(*find_property("flatjointElements"), {1, 4}, s).empty());
  CHECK(s.rings * s.sectors == 4);
}

TEST_CASE("-h lists every property of the table", "[properties]") {
  const std::string help = properties_help("  ");
  for (const PropertySpec& p : properties()) CHECK(help.find(p.name) != std::string::npos);
}

TEST_CASE("-h: the property table's columns line up whatever the length of a name or a default", "[properties]") {
  std::istringstream lines(properties_help("  "));
  std::string header;
  std::getline(lines, header);
  const std::size_t style_at = header.find("style"), default_at = header.find("default"),
                    allowed_at = header.find("allowed");
  for (const PropertySpec& p : properties()) {
    std::string row, meaning;
    std::getline(lines, row);
    std::getline(lines, meaning);
    INFO(row);
    CHECK(row.rfind(std::string("  ") + p.name + " ", 0) == 0);
    CHECK(row.compare(style_at, 1, " ") != 0);
    CHECK(row.compare(style_at - 1, 1, " ") == 0);
    CHECK(row.compare(default_at, default_text(p).size(), default_text(p)) == 0);
    CHECK(row.compare(allowed_at, allowed_text(p).size(), allowed_text(p)) == 0);
    CHECK(meaning.find(p.help) != std::string::npos);
  }
}

#include "bond_columns.h"

TEST_CASE("bond-table columns: docs/compute_flatjoint.md lists every column by its number and name", "[columns]") {
  std::ifstream in(FJ_DOCS_DIR "/compute_flatjoint.md");
  REQUIRE(in.good());
  std::map<int, std::string> documented;
  std::string line;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = cells(line);
    if (c.size() < 2 || c[0].empty() || c[0].find_first_not_of("0123456789") != std::string::npos) continue;
    if (c[1].size() > 2 && c[1].front() == '`') documented[std::stoi(c[0])] = unquote(c[1]);
  }
  REQUIRE(documented.size() == static_cast<size_t>(fj::columns::kCount));
  for (int k = 0; k < fj::columns::kCount; ++k) {
    INFO("column " << k + 1);
    CHECK(documented[k + 1] == fj::columns::kNames[k]);
  }
  CHECK(fj::columns::dump_name("fjl", fj::columns::kCentreX) == "c_fjl[3]");
}

TEST_CASE("a misspelt property name is matched to the nearest one in the table", "[properties]") {
  CHECK(std::string(fj::closest_property("flatjointElement").name) == "flatjointElements");
  CHECK(std::string(fj::closest_property("flatjointRadiusMultipler").name) == "flatjointRadiusMultiplier");
  CHECK(std::string(fj::closest_property("flatjointyoungsmodulus").name) == "flatjointYoungsModulus");
  for (const fj::PropertySpec& s : fj::properties()) CHECK(&fj::closest_property(s.name) == &s);
}
