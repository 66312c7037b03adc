#include "report.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "output.h"
#include "text.h"
#include "vtp.h"

namespace fs = std::filesystem;

namespace fj::post {

std::string report_number(double v) { return std::isfinite(v) ? number_text(v, 6) : "null"; }

std::string csv(const std::vector<std::string>& head, const std::vector<const std::vector<double>*>& cols) {
  std::ostringstream s;
  for (size_t c = 0; c < head.size(); ++c) s << (c ? "," : "") << head[c];
  s << "\n";
  for (size_t r = 0; r < cols[0]->size(); ++r) {
    for (size_t c = 0; c < cols.size(); ++c) s << (c ? "," : "") << report_number((*cols[c])[r]);
    s << "\n";
  }
  return s.str();
}

namespace {
std::string value_text(const ReportValue& v) {
  return v.exact ? std::to_string(static_cast<long>(v.value)) : report_number(v.value);
}

const char* recognised(const std::string& kind) {
  return kind == "bonds" ? "dump (cracks)" : kind == "atoms" ? "dump (displacements)" : "series";
}
}  // namespace

std::string Report::text(const std::string& k) const {
  for (const auto& v : values)
    if (v.key == k) return value_text(v);
  return "";
}

std::string table_text(const std::vector<Report>& reps, const std::vector<std::string>& written) {
  std::string o;
  char b[512];
  for (const Report& r : reps) {
    o += "fjpost: " + r.file + ": recognised: " + r.kind + " " + recognised(r.kind) + "\n";
    for (const auto& v : r.values) {
      std::snprintf(b, sizeof b, "  %-34s ", v.key.c_str());
      o += b + value_text(v) + "\n";
    }
    for (const auto& n : r.notes) o += "  # " + n + "\n";
  }
  for (const auto& f : written) o += "fjpost: wrote " + f + "\n";
  return o;
}

std::string json_text(const std::vector<Report>& reps, const std::vector<std::string>& written) {
  using Json = nlohmann::ordered_json;  // keys in the order of the report
  Json results = Json::array();
  for (const Report& r : reps) {
    Json o;
    o["file"] = r.file, o["kind"] = r.kind;
    for (const auto& v : r.values) {
      if (v.exact) o[v.key] = static_cast<long>(v.value);
      else if (std::isfinite(v.value)) o[v.key] = std::strtod(report_number(v.value).c_str(), nullptr);  // as the table
      else o[v.key] = nullptr;
    }
    o["notes"] = r.notes;
    results.push_back(std::move(o));
  }
  const Json doc = {{"results", std::move(results)}, {"written", written}};
  // file names need not be UTF-8: a bad byte becomes U+FFFD rather than an exception
  return doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

Outputs::Outputs(const std::string& dir, std::vector<std::string>& log) : written(log), dir_(dir) {
  if (fs::exists(dir_) && !fs::exists(fs::path(dir_) / ".fjpost"))
    throw std::runtime_error(dir + ": exists and was not made by fjpost; give another --out");
  fs::create_directories(dir_);
  write_file((fs::path(dir_) / ".fjpost").string(), "made by fjpost\n");
}

std::string Outputs::path(const std::string& name) {
  const std::string p = (fs::path(dir_) / name).string();
  if (!claimed_.insert(p).second)
    throw std::runtime_error("two inputs would both write " + p + ": run fjpost once per input (or per --out)");
  return p;
}

void Outputs::text(const std::string& name, const std::string& body) {
  const std::string p = path(name);
  write_file(p, body);
  written.push_back(p);
}

void Outputs::png(const std::string& name, const std::vector<Curve>& curves, const std::string& xlabel,
                  const std::string& ylabel, const std::string& title) {
  const std::string p = path(name);
  plot_png(p, curves, xlabel, ylabel, titled(title));
  written.push_back(p);
}

void Outputs::polydata(const std::string& name, vtkPolyData* data) {
  const std::string p = path(name);
  write_polydata(p, data);
  written.push_back(p);
}

}  // namespace fj::post
