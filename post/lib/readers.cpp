#include "readers.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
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

}  // namespace

size_t parse_numbers(const char* b, const char* e, std::vector<double>& out, bool& ok) {
  size_t n = 0;
  ok = true;
  while (b < e) {
    while (b < e && (*b == ' ' || *b == '\t' || *b == '\r' || *b == ',')) ++b;
    if (b == e) break;
    double v;
    if (*b == '+') ++b;  // from_chars does not take a leading '+'
    const auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || (r.ptr < e && *r.ptr != ' ' && *r.ptr != '\t' && *r.ptr != '\r' && *r.ptr != ',')) {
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

bool LineReader::next(const char*& begin, const char*& end) {
  for (;;) {
    const char* start = buf_.data() + pos_;
    const char* nl = static_cast<const char*>(std::memchr(start, '\n', len_ - pos_));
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
    // move the partial line to the front, grow if one line fills the buffer, read more
    const size_t rest = len_ - pos_;
    std::memmove(buf_.data(), buf_.data() + pos_, rest);
    pos_ = 0, len_ = rest;
    if (len_ == buf_.size()) buf_.resize(buf_.size() * 2);
    const size_t got = std::fread(buf_.data() + len_, 1, buf_.size() - len_, file_);
    if (got == 0) eof_ = true;
    len_ += got;
  }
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
    if (!ok) throw ParseError(where(path, r.line()) + "not a (finite) number");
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

// ------------------------------------------------------------------ dumps
int Snapshot::index(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

DumpReader::DumpReader(const std::string& path) : lines_(path) {}

void DumpReader::fail(const std::string& what) const { throw ParseError(where(lines_.path(), lines_.line()) + what); }

bool DumpReader::next(Snapshot& s) {
  const long start = lines_.line();
  s.first_line = 0;
  try {
    return read_snapshot(s);
  } catch (const ParseError& err) {
    // a defect in the last, unterminated line of the file, or a header cut by the end of the
    // file, is a truncated last snapshot (its writer was stopped): skipped with a warning
    const char *b, *e;
    if (lines_.terminated() && lines_.next(b, e)) throw;
    if (count_ == 0 && start == 0 && lines_.line() <= 1) throw;
    warnings_.push_back(where(lines_.path(), s.first_line ? s.first_line : start + 1) +
                        "last snapshot truncated (" + err.what() + "); skipped");
    return false;
  }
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
  auto truncated = [&](const std::string& what) {
    warnings_.push_back(where(lines_.path(), s.first_line) + "last snapshot truncated (" + what + "); skipped");
    return false;
  };
  std::vector<double> tmp;
  bool ok;
  if (!more()) return truncated("no step");
  tmp.clear();
  if (parse_numbers(b, e, tmp, ok) != 1 || !ok || tmp[0] != std::floor(tmp[0]) || std::abs(tmp[0]) > 9e15)
    fail("time step: expected one integer");
  s.step = static_cast<long>(tmp[0]);
  if (s.step <= last_step_ && count_ > 0)
    fail("time step " + std::to_string(s.step) + " does not follow " + std::to_string(last_step_));
  if (!more()) return truncated("no count");
  if (!starts_with(b, e, "ITEM: NUMBER OF ")) fail("expected 'ITEM: NUMBER OF ATOMS' or 'ENTRIES'");
  if (!more()) return truncated("no count");
  tmp.clear();
  if (parse_numbers(b, e, tmp, ok) != 1 || !ok || tmp[0] < 0 || tmp[0] != std::floor(tmp[0]) || tmp[0] > 2e9)
    fail("expected the number of rows (an integer 0..2e9)");
  s.rows = static_cast<size_t>(tmp[0]);
  if (!more()) return truncated("no box");
  if (starts_with(b, e, "ITEM: BOX BOUNDS")) {
    for (int d = 0; d < 3; ++d) {
      if (!more()) return truncated("box bounds");
      tmp.clear();
      if (parse_numbers(b, e, tmp, ok) < 2 || !ok) fail("box bounds: expected two numbers");
      s.box[d][0] = tmp[0], s.box[d][1] = tmp[1];
    }
    if (!more()) return truncated("no columns");
  }
  if (starts_with(b, e, "ITEM: ATOMS")) s.local = false;
  else if (starts_with(b, e, "ITEM: ENTRIES")) s.local = true;
  else fail("expected 'ITEM: ATOMS ...' or 'ITEM: ENTRIES ...'");
  auto cols = words(b + (s.local ? 13 : 11), e);
  if (cols.empty()) fail("no column names");
  s.columns = std::move(cols);
  s.values.clear();
  s.values.reserve(std::min<size_t>(s.rows, 1u << 20) * s.columns.size());
  for (size_t r = 0; r < s.rows; ++r) {
    if (!lines_.next(b, e)) return truncated(std::to_string(r) + " of " + std::to_string(s.rows) + " rows");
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
    if (!ok || got != s.columns.size()) {
      const long bad = lines_.line();
      const std::string what = !ok ? "not a number" : std::to_string(got) + " values, the header names " +
                                                          std::to_string(s.columns.size()) + " columns";
      if (!lines_.next(b, e)) return truncated("row " + std::to_string(r + 1) + " cut short");  // the file ends here
      throw ParseError(where(lines_.path(), bad) + what);
    }
    if (!lines_.terminated()) return truncated("row " + std::to_string(r + 1) + " has no newline: cut short");
  }
  last_step_ = s.step;
  ++count_;
  return true;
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
