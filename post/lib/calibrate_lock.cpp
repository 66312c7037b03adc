#include "calibrate_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace fj::post {
namespace {

// The PID the holder wrote into the lock file; 0 when there is none yet.
pid_t read_holder(int fd) {
  char b[32] = {};
  const ssize_t n = pread(fd, b, sizeof b - 1, 0);
  if (n <= 0) return 0;
  char* end = nullptr;
  const long pid = std::strtol(b, &end, 10);
  return end != b && pid > 0 ? static_cast<pid_t>(pid) : 0;
}

// This process's PID as the whole content of the lock file (every write checked).
bool write_holder(int fd) {
  const std::string text = std::to_string(getpid()) + "\n";
  return ftruncate(fd, 0) == 0 && pwrite(fd, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size());
}

std::string kind_of(const fs::file_status& st) { return fs::is_regular_file(st) ? "a regular file" : "a special file"; }

}  // namespace

WorkLock::WorkLock(const std::string& work) {
  const std::string p = path(work);
  fd_ = open(p.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);  // no simulation inherits it
  if (fd_ < 0) throw std::runtime_error(p + ": cannot open the lock file (" + std::strerror(errno) + ")");
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const pid_t holder = err == EWOULDBLOCK ? read_holder(fd_) : 0;
    close(fd_), fd_ = -1;
    if (err != EWOULDBLOCK) throw std::runtime_error(p + ": cannot lock (" + std::strerror(err) + ")");
    const std::string who = holder > 0 ? "fjcalibrate PID " + std::to_string(holder) : "another fjcalibrate (PID not yet written)";
    throw WorkBusy("--work " + work + ": in use by " + who + ", which holds " + p +
                       "; wait for it to end or give another --work (nothing done)",
                   holder);
  }
  if (!write_holder(fd_))  // the lock holds all the same: only a second run's message lacks the PID
    std::fprintf(stderr, "fjcalibrate: warning: %s: cannot write this run's PID (%s); the folder is locked all the same\n",
                 p.c_str(), std::strerror(errno));
}

WorkLock::~WorkLock() {
  if (fd_ >= 0) close(fd_);
}

std::string work_folder_problem(const std::string& work) {
  const fs::path asked = fs::absolute(work);
  std::error_code ec;
  for (fs::path p = asked;; p = p.parent_path()) {
    const fs::file_status st = fs::status(p, ec);
    if (fs::exists(st)) {
      if (fs::is_directory(st)) return "";
      if (p == asked) return "--work " + work + ": " + kind_of(st) + ", not a directory (allowed: a directory, new or of an earlier run)";
      return "--work " + work + ": " + p.string() + " is " + kind_of(st) + ", so no directory can be made under it";
    }
    if (p == p.parent_path()) return "";  // nothing exists up to the root: create_directories reports it
  }
}

}  // namespace fj::post
