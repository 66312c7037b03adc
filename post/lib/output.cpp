#include "output.h"

#include <sys/stat.h>

#include <cerrno>
#include <csignal>
#include <cstdarg>
#include <cstring>
#include <filesystem>
#include <vector>

namespace fj::post {

void ignore_file_size_signal() { std::signal(SIGXFSZ, SIG_IGN); }

WholeFile::WholeFile(const std::string& path) : path_(path), part_(path + ".part") {
  file_ = std::fopen(part_.c_str(), "wb");
  if (!file_) throw WriteError(path_ + ": cannot write (" + std::strerror(errno) + " for " + part_ + ")");
}

WholeFile::~WholeFile() {
  if (file_) std::fclose(file_);
  if (!committed_) std::remove(part_.c_str());
}

void WholeFile::fail(const std::string& why) {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::remove(part_.c_str());
  throw WriteError(path_ + ": cannot write (" + why + "); nothing of it is left");
}

void WholeFile::write(const char* data, size_t n) {
  if (!file_) fail("written after it was closed");
  if (n && std::fwrite(data, 1, n, file_) != n) fail(std::strerror(errno));
  bytes_ += n;
}

void WholeFile::print(const char* format, ...) {
  char small[512];
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(small, sizeof small, format, args);
  va_end(args);
  if (n < 0) {
    va_end(again);
    fail("bad format");
  }
  if (static_cast<size_t>(n) < sizeof small) {
    va_end(again);
    return write(small, static_cast<size_t>(n));
  }
  std::vector<char> big(static_cast<size_t>(n) + 1);
  std::vsnprintf(big.data(), big.size(), format, again);
  va_end(again);
  write(big.data(), static_cast<size_t>(n));
}

void WholeFile::release() {
  if (!file_) return;
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) fail(std::strerror(errno));
}

void WholeFile::rename_onto_path() {
  if (std::rename(part_.c_str(), path_.c_str()) != 0) fail(std::string("rename: ") + std::strerror(errno));
  committed_ = true;
}

void WholeFile::commit() {
  if (!file_) fail("closed before it was committed");
  if (std::fflush(file_) != 0 || std::ferror(file_)) fail(std::strerror(errno));
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) fail(std::strerror(errno));
  struct stat st {};
  if (::stat(part_.c_str(), &st) != 0) fail(std::strerror(errno));
  if (static_cast<size_t>(st.st_size) != bytes_)
    fail(std::to_string(st.st_size) + " of " + std::to_string(bytes_) + " bytes on disk");
  rename_onto_path();
}

void WholeFile::commit_checked(const std::string& problem) {
  release();
  if (!problem.empty()) fail(problem);
  rename_onto_path();
}

int finish(const char* tool, int status) {
  errno = 0;
  if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return status;
  std::fprintf(stderr, "%s: standard output: cannot write (%s); what it printed is incomplete\n", tool,
               errno ? std::strerror(errno) : "write error");
  return 1;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ea, eb;
  namespace fs = std::filesystem;
  const auto ca = fs::weakly_canonical(fs::absolute(a, ea), ea), cb = fs::weakly_canonical(fs::absolute(b, eb), eb);
  return ea || eb ? a == b : ca == cb;
}

void write_file(const std::string& path, const std::string& bytes) {
  WholeFile f(path);
  f.write(bytes);
  f.commit();
}

}  // namespace fj::post
