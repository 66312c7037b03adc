// Streaming readers for what the decks write (no LIGGGHTS types):
//  - series tables of `fix print` / `fix ave/time`: a title line "# <kind> name name ..." and
//    rows of numbers;
//  - LIGGGHTS text dumps (`dump custom`, `dump local`): snapshots of "ITEM: TIMESTEP",
//    "ITEM: NUMBER OF ATOMS|ENTRIES", "ITEM: BOX BOUNDS ...", "ITEM: ATOMS|ENTRIES col ...", rows.
// Errors name the file and line. Memory holds one snapshot at a time.
#pragma once

#include <cstdio>
#include <array>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fj::post {

struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A whole series table, column by column.
struct Series {
  std::string path, kind;  // kind: first word of the title ("tension", "cyclic", "wst", ...)
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::map<std::string, double> meta;  // lines "# @key value" (e.g. the WST geometry)
  std::vector<std::string> warnings;   // e.g. a partly written last line, dropped
  size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  bool has(const std::string& name) const;
  // The column `name`, or LIGGGHTS' `v_name`, `c_name`, `f_name`; throws ParseError naming the file.
  const std::vector<double>& column(const std::string& name) const;
};

Series read_series(const std::string& path);

// Rows of a probe series (periodic homogenisation): strains e_xx e_yy e_zz e_yz e_xz e_xy
// (engineering shear) and stresses s_xx .. s_xy [Pa], Voigt order; throws naming a missing column.
struct ProbeRows {
  std::vector<std::array<double, 6>> strain, stress;
};
ProbeRows probe_rows(const Series& s);

// What kind of file this is from its first non-empty line: "dump", a series kind, "ave/time",
// "empty", or "" (unknown).
std::string sniff(const std::string& path);
// Whether a dump holds local entries (ITEM: ENTRIES) rather than atoms, from its first header only.
bool dump_is_local(const std::string& path);

// Line source over a large buffer: fread blocks, lines split with memchr.
class LineReader {
 public:
  explicit LineReader(const std::string& path);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;
  // Next line without its newline; false at the end. The view stays valid until the next call.
  bool next(const char*& begin, const char*& end);
  long line() const { return line_; }
  bool terminated() const { return terminated_; }  // the last line read ended with a newline
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buf_;
  size_t pos_ = 0, len_ = 0;
  bool eof_ = false, terminated_ = true;
  long line_ = 0;
};

struct Snapshot {
  long step = 0;
  bool local = false;  // ENTRIES (dump local) rather than ATOMS
  std::vector<std::string> columns;
  size_t rows = 0;
  std::vector<double> values;  // row-major, rows x columns.size()
  double box[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  long first_line = 0;  // line of its ITEM: TIMESTEP
  double at(size_t row, size_t col) const { return values[row * columns.size() + col]; }
  int index(const std::string& name) const;  // -1 when absent
};

class DumpReader {
 public:
  explicit DumpReader(const std::string& path);
  // Reads the next snapshot into s (its buffers are reused); false at the end. A truncated last
  // snapshot is skipped with a warning; any other defect throws ParseError with file:line.
  bool next(Snapshot& s);
  const std::vector<std::string>& warnings() const { return warnings_; }
  long snapshots() const { return count_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  bool read_snapshot(Snapshot& s);
  LineReader lines_;
  std::vector<std::string> warnings_;
  long count_ = 0, last_step_ = -1;
  bool pending_ = false;  // a line "ITEM: TIMESTEP" already read
};

// Parses whitespace-separated finite doubles of [b, e) into out (appended); returns how many;
// ok = false at the first token that is not a finite number.
size_t parse_numbers(const char* b, const char* e, std::vector<double>& out, bool& ok);

}  // namespace fj::post
