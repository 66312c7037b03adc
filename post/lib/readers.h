// Streaming readers for what the decks write (no LIGGGHTS types):
//  - series tables of `fix print` / `fix ave/time`: a title line "# <kind> name name ..." and
//    rows of numbers;
//  - LIGGGHTS text dumps (`dump custom`, `dump local`): snapshots of "ITEM: TIMESTEP",
//    "ITEM: NUMBER OF ATOMS|ENTRIES", "ITEM: BOX BOUNDS ...", "ITEM: ATOMS|ENTRIES col ...", rows.
// Errors name the file and line. Memory holds one snapshot at a time.
#pragma once

#include <cstdio>
#include <array>
#include <functional>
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

// A series that went through checkpoints (in.tension, in.wst -var checkpoint): PATH (its metadata,
// title and the rows up to the first checkpoint) and the segments beside it, PATH's stem
// "_from_S.txt" (the rows of the run continued from the checkpoint at step S), joined in memory:
// a segment's rows count up to the step the next one starts from (a segment stopped after a later
// checkpoint left rows that the continued one wrote again), as examples/wst/join_series.sh joins
// them on disk (which keeps no step-0 row; fix print writes none). Without segments:
// read_series(PATH). The last segment may hold its title alone (just started). Throws ParseError
// when a segment's columns differ from PATH's, or PATH or a segment ends before the step the next
// segment starts from (rows lost).
Series read_series_segments(const std::string& path);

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

// Longest line a reader takes: a longer one (a binary file, a file without line breaks) is
// refused with file:line instead of being held in memory whole.
constexpr size_t kMaxLineBytes = size_t(1) << 20;

// Line source over a large buffer: fread blocks, lines split with memchr; lines longer than
// kMaxLineBytes throw ParseError naming the file and line.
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
  bool at_end();  // no line follows the last one read (reads ahead, consumes nothing)
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buf_;
  size_t pos_ = 0, len_ = 0;
  bool eof_ = false, terminated_ = true;
  long line_ = 0;
  void fill();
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
  // Throws "PATH: a bond (local) dump whose only snapshot is truncated (...)" (or a dump of atoms,
  // or a dump cut before its header says which) when no snapshot was complete; else "no snapshot".
  [[noreturn]] void fail_no_snapshot() const;

 private:
  [[noreturn]] void fail(const std::string& what) const;
  bool read_snapshot(Snapshot& s);
  bool read_rows(Snapshot& s);
  bool truncated(long first_line, const std::string& what, long at = 0);  // warns; false
  std::string row_defect(const Snapshot& s, const char* b, const char* e, size_t got, bool ok);
  LineReader lines_;
  std::vector<std::string> warnings_;
  std::string cut_;  // "file:line: what" of the truncated last snapshot
  long count_ = 0, last_step_ = -1;
  int kind_ = -1;         // of the first header: 1 ENTRIES (local), 0 ATOMS, -1 not seen
  bool pending_ = false;  // a line "ITEM: TIMESTEP" already read
};

// The snapshot at `step` of a dump (the last complete one when step < 0); the reader's warnings
// (a truncated last snapshot skipped) are appended to `warnings`. Throws ParseError naming the
// file when no snapshot is complete or none is at `step`.
Snapshot pick_snapshot(const std::string& path, long step, std::vector<std::string>& warnings);

// Rows of a plain table of numbers (whitespace or commas between them; blank lines and lines
// starting with '#' skipped), each passed to `row` with its line number. A value that is not a
// finite number throws ParseError with file:line and column; an unterminated last line that does
// not parse (a file still being written) is dropped with a warning appended to `warnings`.
void read_rows(const std::string& path, const std::function<void(const std::vector<double>&, long)>& row,
               std::vector<std::string>& warnings);

// "column K (NAME): 'TEXT' is not a finite number" for the first bad value of a row whose
// parse_numbers stopped after `parsed` values; NAME left out when `names` has no such column.
std::string bad_value(const char* b, const char* e, size_t parsed, const std::vector<std::string>& names);

// Parses whitespace-separated finite doubles of [b, e) into out (appended); returns how many;
// ok = false at the first token that is not a finite number.
size_t parse_numbers(const char* b, const char* e, std::vector<double>& out, bool& ok);

}  // namespace fj::post
