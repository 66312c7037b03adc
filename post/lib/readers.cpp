#include "readers.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fj::post {
namespace {

std::string where(const std::string& path, long line) { return path + ":" + std::to_string(line) + ": "; }

bool starts_with(const char* b, const char* e, const char* prefix) {
  const size_t n = std::strlen(prefix);
  return static_cast<size_t>(e - b) >= n && std::memcmp(b, prefix, n) == 0;
}

std::vector<std::string> words(const char* b, const char* e) {
  std::vector<std::string> out;
  std::istringstream s(std::string(b, e));
  std::string w;
  while (s >> w) out.push_back(w);
  return out;
}

bool blank(const char* b, const char* e) {
  for (; b < e; ++b)
    if (*b != ' ' && *b != '\t' && *b != '\r') return false;
  return true;
}

bool separator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; }

}  // namespace

std::string bad_value(const char* b, const char* e, size_t parsed, const std::vector<std::string>& names) {
  for (size_t k = 0;; ++k) {  // the token after the `parsed` good ones
    while (b < e && separator(*b)) ++b;
    const char* t = b;
    while (b < e && !separator(*b)) ++b;
    if (k < parsed) continue;
    std::string text(t, std::min<size_t>(static_cast<size_t>(b - t), 40));
    return "column " + std::to_string(parsed + 1) + (parsed < names.size() ? " (" + names[parsed] + ")" : "") + ": '" +
           text + "' is not a finite number";
  }
}

size_t parse_numbers(const char* b, const char* e, std::vector<double>& out, bool& ok) {
  size_t n = 0;
  ok = true;
  while (b < e) {
    while (b < e && separator(*b)) ++b;
    if (b == e) break;
    double v;
    if (*b == '+') ++b;  // from_chars does not take a leading '+'
    const auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || (r.ptr < e && !separator(*r.ptr))) {
      if (r.ec == std::errc::result_out_of_range) {  // denormals: take them as they are
        v = std::strtod(std::string(b, r.ptr).c_str(), nullptr);
      } else {
        ok = false;
        return n;
      }
    }
    if (!std::isfinite(v)) {  // nan, inf, or out of range: a run that blew up, not data
      ok = false;
      return n;
    }
    out.push_back(v);
    ++n;
    b = r.ptr;
  }
  return n;
}

// ------------------------------------------------------------------ LineReader
LineReader::LineReader(const std::string& path) : path_(path), buf_(1 << 22) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw ParseError(path + ": cannot open: " + std::strerror(errno));
}

LineReader::~LineReader() {
  if (file_) std::fclose(file_);
}

void LineReader::fill() {
  // move the partial line to the front and read more; the buffer (4 MiB) holds the longest line
  const size_t rest = len_ - pos_;
  std::memmove(buf_.data(), buf_.data() + pos_, rest);
  pos_ = 0, len_ = rest;
  const size_t got = std::fread(buf_.data() + len_, 1, buf_.size() - len_, file_);
  if (got == 0) eof_ = true;
  len_ += got;
}

bool LineReader::next(const char*& begin, const char*& end) {
  for (;;) {
    const char* start = buf_.data() + pos_;
    const char* nl = static_cast<const char*>(std::memchr(start, '\n', len_ - pos_));
    if (len_ - pos_ > kMaxLineBytes && (!nl || static_cast<size_t>(nl - start) > kMaxLineBytes))
      throw ParseError(where(path_, line_ + 1) + "line longer than " + std::to_string(kMaxLineBytes) +
                       " bytes (1 MiB, the longest a line may be): not a text table or dump");
    if (nl) {
      begin = start, end = nl;
      terminated_ = true;
      pos_ = static_cast<size_t>(nl - buf_.data()) + 1;
      ++line_;
      return true;
    }
    if (eof_) {
      if (pos_ == len_) return false;
      begin = start, end = buf_.data() + len_;  // last line without a newline
      pos_ = len_;
      terminated_ = false;
      ++line_;
      return true;
    }
    fill();
  }
}

bool LineReader::at_end() {
  if (pos_ == len_ && !eof_) fill();
  return pos_ == len_ && eof_;
}

// ------------------------------------------------------------------ series tables
bool Series::has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& Series::column(const std::string& name) const {
  for (const char* prefix : {"", "v_", "c_", "f_"}) {
    const auto it = std::find(names.begin(), names.end(), prefix + name);
    if (it != names.end()) return columns[static_cast<size_t>(it - names.begin())];
  }
  throw ParseError(path + ": missing column '" + name + "' (the " + (kind.empty() ? "analysis" : kind + " analysis") +
                   " needs it)");
}

bool dump_is_local(const std::string& path) {
  LineReader r(path);
  const char *b, *e;
  while (r.next(b, e)) {
    if (starts_with(b, e, "ITEM: ENTRIES")) return true;
    if (starts_with(b, e, "ITEM: ATOMS")) return false;
  }
  return false;
}

std::string sniff(const std::string& path) {
  LineReader r(path);
  const char *b, *e;
  while (r.next(b, e)) {
    if (blank(b, e)) continue;
    if (starts_with(b, e, "ITEM: TIMESTEP")) return "dump";
    if (*b == '#') {
      const auto w = words(b + 1, e);
      if (!w.empty() && w[0][0] == '@') continue;  // metadata line
      if (!w.empty() && w[0] == "Time-averaged") return "ave/time";
      return w.empty() ? "" : w[0];
    }
    return "";
  }
  return "empty";
}

Series read_series(const std::string& path) {
  LineReader r(path);
  Series s;
  s.path = path;
  const char *b, *e;
  std::vector<double> row;
  long title_line = 0, last_step_line = 0;
  bool ave_time = false;
  double last_step = -1e300;
  while (r.next(b, e)) {
    if (blank(b, e)) continue;
    if (*b == '#') {
      const auto w = words(b + 1, e);
      if (!w.empty() && w[0].size() > 1 && w[0][0] == '@') {
        std::vector<double> v;
        bool ok = false;
        if (w.size() == 2) parse_numbers(w[1].data(), w[1].data() + w[1].size(), v, ok);
        if (!ok || v.size() != 1) throw ParseError(where(path, r.line()) + "expected '# @key number'");
        s.meta[w[0].substr(1)] = v[0];
        continue;
      }
      if (!w.empty() && w[0] == "Time-averaged") {  // fix ave/time: its column line follows; no kind
        ave_time = true;
        continue;
      }
      if (s.names.empty()) {
        if (ave_time) {
          if (w.empty()) throw ParseError(where(path, r.line()) + "fix ave/time: expected the column names");
          s.names = w;
          if (s.names[0] == "TimeStep") s.names[0] = "step";
        } else {
          if (w.size() < 2) throw ParseError(where(path, r.line()) + "title needs a kind and column names");
          s.kind = w[0];
          s.names.assign(w.begin() + 1, w.end());
        }
        s.columns.assign(s.names.size(), {});
        title_line = r.line();
      }
      continue;
    }
    if (s.names.empty()) throw ParseError(where(path, r.line()) + "not a series table: no title line '# <kind> <columns>' before the data");
    row.clear();
    bool ok;
    parse_numbers(b, e, row, ok);
    if ((!ok || row.size() != s.names.size()) && !r.terminated()) {  // a live fix print file: last line half written
      s.warnings.push_back(where(path, r.line()) + "last line incomplete; dropped");
      break;
    }
    if (!ok) throw ParseError(where(path, r.line()) + "not a (finite) number: " + bad_value(b, e, row.size(), s.names));
    if (row.size() != s.names.size())
      throw ParseError(where(path, r.line()) + std::to_string(row.size()) + " values, the title (line " +
                       std::to_string(title_line) + ") names " + std::to_string(s.names.size()));
    if (s.names[0] == "step") {
      if (row[0] <= last_step)
        throw ParseError(where(path, r.line()) + "step " + std::to_string(static_cast<long>(row[0])) +
                         " does not follow step " + std::to_string(static_cast<long>(last_step)) + " (line " +
                         std::to_string(last_step_line) + ")");
      last_step = row[0], last_step_line = r.line();
    }
    for (size_t c = 0; c < row.size(); ++c) s.columns[c].push_back(row[c]);
  }
  if (s.names.empty()) throw ParseError(path + ": empty file, or no title line '# <kind> <columns>'");
  if (s.rows() == 0) throw ParseError(path + ": a title but no data rows");
  return s;
}

namespace {
// The checkpoint steps S of the segments STEM_from_S.txt beside PATH = DIR/STEM.txt, in order.
std::vector<long> segment_starts(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string prefix = p.stem().string() + "_from_";
  std::vector<long> starts;
  std::error_code ec;
  for (const auto& f : std::filesystem::directory_iterator(p.parent_path().empty() ? "." : p.parent_path(), ec)) {
    const std::string n = f.path().filename().string();
    if (n.size() <= prefix.size() + 4 || n.compare(0, prefix.size(), prefix) != 0 || n.compare(n.size() - 4, 4, ".txt") != 0)
      continue;
    const std::string digits = n.substr(prefix.size(), n.size() - prefix.size() - 4);
    if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
    starts.push_back(std::stol(digits));
  }
  std::sort(starts.begin(), starts.end());
  return starts;
}

// True when PATH holds a line other than blanks and '#' lines (a segment just started has its title only).
bool has_rows(const std::string& path) {
  std::ifstream f(path);
  std::string l;
  while (std::getline(f, l))
    if (l.find_first_not_of(" \t\r") != std::string::npos && l[l.find_first_not_of(" \t\r")] != '#') return true;
  return false;
}

// A series that does not reach the step the next segment starts from lost rows: refused, named.
void check_reaches(const Series& s, long next) {
  if (s.columns[0].back() < static_cast<double>(next))
    throw ParseError(s.path + ": its rows end at step " + std::to_string(static_cast<long>(s.columns[0].back())) +
                     ", before step " + std::to_string(next) + " where the next segment starts (rows lost)");
}

// Appends the rows of `from` with lo < step <= hi (hi < 0: no upper bound) to `to`.
void append_rows(Series& to, const Series& from, double lo, double hi) {
  const auto& step = from.columns[0];
  for (size_t r = 0; r < from.rows(); ++r)
    if (step[r] > lo && (hi < 0 || step[r] <= hi))
      for (size_t c = 0; c < from.columns.size(); ++c) to.columns[c].push_back(from.columns[c][r]);
}
}  // namespace

Series read_series_segments(const std::string& path) {
  const std::vector<long> starts = segment_starts(path);
  Series s = read_series(path);
  if (starts.empty()) return s;
  if (s.names.empty() || s.names[0] != "step") throw ParseError(path + ": segments beside a series without a step column");
  check_reaches(s, starts[0]);
  Series joined = s;
  for (auto& c : joined.columns) c.clear();
  append_rows(joined, s, -1e300, static_cast<double>(starts[0]));
  const std::string stem = path.substr(0, path.size() - 4);  // ".txt" off
  for (size_t k = 0; k < starts.size(); ++k) {
    const std::string seg = stem + "_from_" + std::to_string(starts[k]) + ".txt";
    if (k + 1 == starts.size() && !has_rows(seg)) continue;  // a segment just started: its title, no row yet
    const Series g = read_series(seg);
    if (g.names != s.names) throw ParseError(seg + ": its columns differ from those of " + path);
    if (k + 1 < starts.size()) check_reaches(g, starts[k + 1]);
    append_rows(joined, g, static_cast<double>(starts[k]), k + 1 < starts.size() ? static_cast<double>(starts[k + 1]) : -1);
    joined.warnings.insert(joined.warnings.end(), g.warnings.begin(), g.warnings.end());
  }
  return joined;
}

// ------------------------------------------------------------------ dumps
int Snapshot::index(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

DumpReader::DumpReader(const std::string& path) : lines_(path) {}

void DumpReader::fail(const std::string& what) const { throw ParseError(where(lines_.path(), lines_.line()) + what); }

void DumpReader::fail_no_snapshot() const {
  const std::string kind = kind_ == 1 ? "a bond (local) dump" : kind_ == 0 ? "a dump of atoms" : "a LIGGGHTS dump";
  if (cut_.empty()) throw ParseError(lines_.path() + ": " + kind + " without a complete snapshot");
  throw ParseError(lines_.path() + ": " + kind + " whose only snapshot is truncated: " + cut_ + "; nothing to analyse");
}

bool DumpReader::next(Snapshot& s) {
  const long start = lines_.line();
  s.first_line = 0;
  try {
    return read_snapshot(s);
  } catch (const ParseError& err) {
    // a defect in the last line of the file, unterminated (its writer was stopped mid-line), is
    // a truncated last snapshot: skipped with a warning. A whole line (it ends with a newline)
    // is data, and its defect an error.
    if (lines_.terminated()) throw;
    if (count_ == 0 && start == 0 && lines_.line() <= 1) throw;
    return truncated(s.first_line ? s.first_line : start + 1, err.what());
  }
}

bool DumpReader::truncated(long first_line, const std::string& what, long at) {
  cut_ = where(lines_.path(), at ? at : first_line) + what;
  warnings_.push_back(where(lines_.path(), first_line) + "last snapshot truncated (" + what + "); skipped");
  return false;
}

bool DumpReader::read_snapshot(Snapshot& s) {
  const char *b, *e;
  if (!pending_) {
    do {
      if (!lines_.next(b, e)) {
        if (count_ == 0) throw ParseError(lines_.path() + ": empty file");
        return false;
      }
    } while (blank(b, e));
    if (!starts_with(b, e, "ITEM: TIMESTEP"))
      fail(count_ == 0 ? "not a LIGGGHTS dump: expected 'ITEM: TIMESTEP'" : "expected 'ITEM: TIMESTEP'");
  }
  pending_ = false;
  s.first_line = lines_.line();
  auto more = [&] { return lines_.next(b, e); };  // false: the file ends inside this snapshot
  std::vector<double> tmp;
  bool ok;
  if (!more()) return truncated(s.first_line, "no step");
  tmp.clear();
  if (parse_numbers(b, e, tmp, ok) != 1 || !ok || tmp[0] != std::floor(tmp[0]) || std::abs(tmp[0]) > 9e15)
    fail("time step: expected one integer");
  s.step = static_cast<long>(tmp[0]);
  if (s.step <= last_step_ && count_ > 0)
    fail("time step " + std::to_string(s.step) + " does not follow " + std::to_string(last_step_) +
         " (time steps go backwards or repeat)");
  if (!more()) return truncated(s.first_line, "no count");
  if (!starts_with(b, e, "ITEM: NUMBER OF ")) fail("expected 'ITEM: NUMBER OF ATOMS' or 'ENTRIES'");
  if (!more()) return truncated(s.first_line, "no count");
  tmp.clear();
  if (parse_numbers(b, e, tmp, ok) != 1 || !ok || tmp[0] < 0 || tmp[0] != std::floor(tmp[0]) || tmp[0] > 2e9)
    fail("expected the number of rows (an integer 0..2e9)");
  s.rows = static_cast<size_t>(tmp[0]);
  if (!more()) return truncated(s.first_line, "no box");
  if (starts_with(b, e, "ITEM: BOX BOUNDS")) {
    for (int d = 0; d < 3; ++d) {
      if (!more()) return truncated(s.first_line, "box bounds");
      tmp.clear();
      if (parse_numbers(b, e, tmp, ok) < 2 || !ok) fail("box bounds: expected two numbers");
      s.box[d][0] = tmp[0], s.box[d][1] = tmp[1];
    }
    if (!more()) return truncated(s.first_line, "no columns");
  }
  if (starts_with(b, e, "ITEM: ATOMS")) s.local = false;
  else if (starts_with(b, e, "ITEM: ENTRIES")) s.local = true;
  else fail("expected 'ITEM: ATOMS ...' or 'ITEM: ENTRIES ...'");
  if (kind_ < 0) kind_ = s.local ? 1 : 0;
  auto cols = words(b + (s.local ? 13 : 11), e);
  if (cols.empty()) fail("no column names");
  s.columns = std::move(cols);
  return read_rows(s);
}

// What is wrong with a whole row (it ends with a newline) that did not parse as the header's columns.
std::string DumpReader::row_defect(const Snapshot& s, const char* b, const char* e, size_t got, bool ok) {
  const std::string what = !ok ? bad_value(b, e, got, s.columns)
                               : std::to_string(got) + " values, the header names " + std::to_string(s.columns.size()) + " columns";
  return lines_.at_end() ? what + " (the last line, but whole: it ends with a newline, so it is not a row cut off by a stopped writer)"
                         : what;
}

bool DumpReader::read_rows(Snapshot& s) {
  const char *b, *e;
  bool ok;
  s.values.clear();
  s.values.reserve(std::min<size_t>(s.rows, 1u << 20) * s.columns.size());
  for (size_t r = 0; r < s.rows; ++r) {
    if (!lines_.next(b, e))
      return truncated(s.first_line, "it has " + std::to_string(r) + (s.local ? " entries" : " atoms") + ", its header says " +
                              std::to_string(s.rows));
    if (starts_with(b, e, "ITEM:")) {
      if (starts_with(b, e, "ITEM: TIMESTEP")) {  // a snapshot cut short by a restarted writer
        pending_ = true;
        warnings_.push_back(where(lines_.path(), s.first_line) + "snapshot has " + std::to_string(r) + " of " +
                            std::to_string(s.rows) + " rows; skipped");
        return next(s);
      }
      fail("unexpected " + std::string(b, e));
    }
    const size_t got = parse_numbers(b, e, s.values, ok);
    const std::string row = std::to_string(r + 1);
    if ((!ok || got != s.columns.size()) && lines_.terminated()) {
      if (!(ok && got < s.columns.size() && lines_.at_end())) fail(row_defect(s, b, e, got, ok));
      return truncated(s.first_line, std::string(s.local ? "entry" : "row") + " has " + std::to_string(got) +
                                         " values, header names " + std::to_string(s.columns.size()) + " columns (row " +
                                         row + " of " + std::to_string(s.rows) + "): cut short at the end of the file",
                       lines_.line());
    }
    if (!lines_.terminated()) return truncated(s.first_line, "row " + row + " has no newline: cut short", lines_.line());
  }
  last_step_ = s.step;
  ++count_;
  return true;
}

Snapshot pick_snapshot(const std::string& path, long step, std::vector<std::string>& warnings) {
  DumpReader reader(path);
  Snapshot cur, best;
  bool found = false;
  while (!found && reader.next(cur)) {
    if (step >= 0 && cur.step != step) continue;
    std::swap(cur, best);  // cur keeps the older buffers for reuse
    found = step >= 0;
  }
  warnings.insert(warnings.end(), reader.warnings().begin(), reader.warnings().end());
  if (reader.snapshots() == 0) reader.fail_no_snapshot();
  if (step >= 0 && !found) throw ParseError(path + ": no complete snapshot at step " + std::to_string(step));
  return best;
}

void read_rows(const std::string& path, const std::function<void(const std::vector<double>&, long)>& row,
               std::vector<std::string>& warnings) {
  LineReader r(path);
  const char *b, *e;
  std::vector<double> v;
  bool ok;
  while (r.next(b, e)) {
    if (blank(b, e) || *b == '#') continue;
    v.clear();
    parse_numbers(b, e, v, ok);
    if (!ok && !r.terminated()) {
      warnings.push_back(where(path, r.line()) + "last line incomplete; dropped");
      break;
    }
    if (!ok) throw ParseError(where(path, r.line()) + bad_value(b, e, v.size(), {}));
    row(v, r.line());
  }
}

ProbeRows probe_rows(const Series& s) {
  static const char* comp[6] = {"xx", "yy", "zz", "yz", "xz", "xy"};
  ProbeRows r;
  r.strain.resize(s.rows()), r.stress.resize(s.rows());
  for (int j = 0; j < 6; ++j) {
    const auto& ec = s.column(std::string("e_") + comp[j]);
    const auto& sc = s.column(std::string("s_") + comp[j]);
    for (size_t i = 0; i < s.rows(); ++i) r.strain[i][j] = ec[i], r.stress[i][j] = sc[i];
  }
  return r;
}

}  // namespace fj::post
