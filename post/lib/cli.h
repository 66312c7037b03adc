// The tools' command lines (CLI11, header-only like CLI11 itself): one exit status for every bad
// option, and numbers that must be finite and lie in a stated range.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace fj::post::cli {

constexpr int kBadOption = 2;  // the exit status of a bad option or a missing file (docs)

// Parses; -1 to go on, else the status to exit with: 0 after --help, kBadOption for any error
// (CLI11's own codes are 100 and up), with "TOOL: message" on stderr.
inline int parse(CLI::App& app, int argc, char** argv, const char* tool) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, "%s: %s (%s --help lists the options)\n", tool, e.what(), tool);
    return kBadOption;
  }
}

inline std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// A finite number in [lo, hi], ends open as asked; the message names the value and the range
// (CLI11 puts the option's name in front).
inline CLI::Validator finite(double lo, double hi, bool lo_open = false, bool hi_open = false,
                             const std::string& unit = "") {
  const std::string range = std::string(lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
                            (hi_open ? ")" : "]") + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool number = !text.empty() && end && *end == '\0' && std::isfinite(v);
        const bool inside = number && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
        return inside ? std::string() : text + ": allowed " + range + " (a finite number)";
      },
      "finite in " + range);
}

}  // namespace fj::post::cli
