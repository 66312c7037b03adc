// The tools' command lines (CLI11, header-only like CLI11 itself): one exit status for every bad
// option, and numbers that must be finite and lie in a stated range.
#pragma once

#include <CLI/CLI.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "text.h"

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

// Validators: the message names the value and what is allowed (CLI11 puts the option's name in
// front: "--phi: 0.7: allowed (0, 0.66] (a finite number)").

// A finite number in [lo, hi], ends open as asked (hi = inf: no upper bound, "(0, inf)").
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

// A whole number in [lo, hi] (decimal digits, an optional sign).
inline CLI::Validator whole(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        const bool number = !text.empty() && end && *end == '\0' && errno == 0;
        return number && v >= lo && v <= hi ? std::string() : text + ": allowed " + range + " (a whole number)";
      },
      "whole in " + range);
}

// One of the given words: "xq: allowed box, cylinder".
inline CLI::Validator one_of(const std::vector<std::string>& words) {
  std::string list;
  for (const auto& w : words) list += (list.empty() ? "" : ", ") + w;
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        for (const auto& w : words)
          if (text == w) return std::string();
        return text + ": allowed " + list;
      },
      "one of " + list);
}

// A LIGGGHTS ID (compute, fix): letters, digits and underscores.
inline CLI::Validator identifier() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        bool ok = !text.empty();
        for (const char c : text) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
        return ok ? std::string() : text + ": allowed letters, digits and underscores (a LIGGGHTS ID)";
      },
      "ID");
}

// A line of text (a plot title): 1 to `most` printable characters, no control characters.
inline CLI::Validator text_line(size_t most) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        bool ok = !text.empty() && text.size() <= most;
        for (const char c : text) ok = ok && !std::iscntrl(static_cast<unsigned char>(c));
        return ok ? std::string() : "'" + text.substr(0, most) + "': allowed 1 to " + std::to_string(most) + " characters, no control characters";
      },
      "TEXT");
}

}  // namespace fj::post::cli
