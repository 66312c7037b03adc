// Times of the static solver's phases: CPU seconds of the process (one thread), not wall time,
// so that a figure measured on a shared machine is what one core spends on it.
#pragma once

#include <ctime>

namespace fjs {

inline double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Stopwatch {
  double start = cpu_seconds();
  double seconds() const { return cpu_seconds() - start; }
  void reset() { start = cpu_seconds(); }
};

}  // namespace fjs
