// Output files written whole or not at all, for every tool (fjpost, fj_bonds, fj_plot, fj_pack,
// fjcalibrate). The bytes go to PATH.part; every write, the flush and the close are checked, the
// size on disk must equal what was written, and only then is PATH.part renamed onto PATH. On any
// failure (a full disk, a file-size limit, a missing directory) PATH.part is removed and
// WriteError names the file and the cause: a file is whole, or absent with a non-zero exit.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace fj::post {

struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file-size limit (ulimit -f) then fails the write with EFBIG, checked like a full disk,
// instead of killing the process with SIGXFSZ and leaving a .part behind. Call first in main().
void ignore_file_size_signal();

class WholeFile {
 public:
  explicit WholeFile(const std::string& path);  // creates PATH.part; throws WriteError
  ~WholeFile();                                  // removes PATH.part unless committed
  WholeFile(const WholeFile&) = delete;
  WholeFile& operator=(const WholeFile&) = delete;

  void write(const char* data, size_t n);  // throws WriteError at the first failed write
  void write(const std::string& s) { write(s.data(), s.size()); }
  void print(const char* format, ...) __attribute__((format(printf, 2, 3)));
  // Flush and close (checked), size on disk == bytes written, rename onto PATH.
  void commit();

  // For a library that writes the file by name itself (PLplot): release() closes this handle;
  // the library writes part(); commit_checked(problem) renames it when `problem` is empty (the
  // caller's check of the written file found it whole), else throws WriteError with it.
  const std::string& part() const { return part_; }
  const std::string& path() const { return path_; }
  void release();
  void commit_checked(const std::string& problem);

 private:
  [[noreturn]] void fail(const std::string& why);
  void rename_onto_path();
  std::string path_, part_;
  std::FILE* file_ = nullptr;
  size_t bytes_ = 0;
  bool committed_ = false;
};

// The exit status after a tool's last output: `status`, or 1 with "TOOL: standard output: cannot
// write (...)" on stderr when stdout could not be written whole (a redirection to a full disk).
int finish(const char* tool, int status);

// Whether two paths name one file (after resolving ".", "..", links; the files need not exist).
bool same_file(const std::string& a, const std::string& b);

// The whole of `bytes` as PATH (through WholeFile).
void write_file(const std::string& path, const std::string& bytes);

}  // namespace fj::post
