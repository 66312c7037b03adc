// fjpost's results and output directory: a report of ordered key/value pairs per input, printed
// as a table or as JSON (nlohmann-json), and the files of one run written whole into a directory
// made by fjpost (docs/fjpost.md). VTK types only by pointer: the tools that write .vtp link VTK.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "plot.h"

class vtkPolyData;

namespace fj::post {

// Numbers for the table, CSV and JSON to 6 digits; non-finite as null (valid JSON).
std::string report_number(double v);

// A CSV text: the header, then one row per index of the (equally long) columns.
std::string csv(const std::vector<std::string>& head, const std::vector<const std::vector<double>*>& cols);

struct ReportValue {
  std::string key;
  double value = 0;
  bool exact = false;  // a count or a step: printed whole, not to 6 digits
};

// Results as ordered key/value pairs: printed as a table or as JSON.
struct Report {
  std::string file, kind;
  std::vector<ReportValue> values;
  std::vector<std::string> notes;
  void add(const std::string& k, double v) { values.push_back({k, v, false}); }
  void count(const std::string& k, long v) { values.push_back({k, static_cast<double>(v), true}); }
  // The value's text as the table prints it ("" when there is no such key).
  std::string text(const std::string& k) const;
};

// The table on stdout: per report "fjpost: FILE: recognised: KIND ...", "  key value" rows, "  # note"
// lines, then "fjpost: wrote FILE" per written file.
std::string table_text(const std::vector<Report>& reps, const std::vector<std::string>& written);
// {"results": [{"file", "kind", values..., "notes"}...], "written": [...]}: values rounded as in
// the table, in the library's shortest round-trip form (5e10 as 50000000000.0), counts as integers.
std::string json_text(const std::vector<Report>& reps, const std::vector<std::string>& written);

// Output directory: created by fjpost (marked by .fjpost) or refused; files written whole.
class Outputs {
 public:
  Outputs(const std::string& dir, std::vector<std::string>& log);
  // The path for a new output; two inputs of one run may not write the same file.
  std::string path(const std::string& name);
  std::string dir() const { return dir_; }
  void text(const std::string& name, const std::string& body);
  void png(const std::string& name, const std::vector<Curve>& curves, const std::string& xlabel, const std::string& ylabel,
           const std::string& title);
  void polydata(const std::string& name, vtkPolyData* data);  // VTK XML PolyData (vtp.h)
  // A plot title with the run's prefix (fjpost --title: the case and its load) in front.
  std::string titled(const std::string& title) const { return title_prefix.empty() ? title : title_prefix + ": " + title; }
  std::vector<std::string>& written;  // whole files, in order
  std::string title_prefix;

 private:
  std::string dir_;
  std::set<std::string> claimed_;
};

}  // namespace fj::post
