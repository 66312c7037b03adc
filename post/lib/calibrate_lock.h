// fjcalibrate's hold on its --work folder (docs/fjcalibrate.md, "One run per folder"): an
// exclusive flock(2) on WORK/fjcalibrate.lock for the whole run, so that a second fjcalibrate on
// the same folder refuses at once instead of running every simulation a second time into the same
// log and sims/NNNN folders. The file keeps the holder's PID; it stays after the run (the lock is
// the flock, released by the kernel however the holder ends, not the file's existence).
#pragma once

#include <sys/types.h>

#include <stdexcept>
#include <string>

namespace fj::post {

// Another process holds the folder: holder is its PID (0 when it has not written it yet).
struct WorkBusy : std::runtime_error {
  WorkBusy(const std::string& what, pid_t pid) : std::runtime_error(what), holder(pid) {}
  pid_t holder;
};

class WorkLock {
 public:
  // Locks WORK/fjcalibrate.lock (made when missing) without waiting and writes this PID into it
  // (a warning on stderr when that write fails, e.g. on a full disk: the lock holds all the same);
  // throws WorkBusy when another process holds it, std::runtime_error when it cannot be opened.
  explicit WorkLock(const std::string& work);
  ~WorkLock();  // closes the descriptor: the kernel releases the lock
  WorkLock(const WorkLock&) = delete;
  WorkLock& operator=(const WorkLock&) = delete;
  static std::string path(const std::string& work) { return work + "/fjcalibrate.lock"; }

 private:
  int fd_ = -1;
};

// Why `work` cannot be fjcalibrate's folder ("" when it is a directory or can be made one): it is
// a file, or a component of its path is.
std::string work_folder_problem(const std::string& work);

}  // namespace fj::post
