// One way for the add-on's styles to talk: a line on the screen and in the log (rank 0), an
// error before any work (all ranks), and a stop found by one rank that is flushed before the
// abort. Numbers in messages print with 6 significant digits.
#pragma once

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "comm.h"
#include "error.h"
#include "lammps.h"
#include "universe.h"

namespace fjl {

// A whole finite number in s (a fix's argument), or false.
inline bool parse_number(const char* s, double& v) {
  char* end = nullptr;
  v = std::strtod(s, &end);
  return end != s && *end == '\0' && std::isfinite(v);
}

inline std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A line on rank 0's screen and log.
inline void say(LAMMPS_NS::LAMMPS* lmp, const std::string& line) {
  if (lmp->comm->me != 0) return;
  if (lmp->screen) fprintf(lmp->screen, "%s\n", line.c_str());
  if (lmp->logfile) fprintf(lmp->logfile, "%s\n", line.c_str());
}

// One error line, flushed, on each of this rank's sinks (screen: stdout on every rank in LIGGGHTS
// 3.8; log: rank 0 only); stderr when the rank has neither.
inline void write_error_line(LAMMPS_NS::LAMMPS* lmp, const std::string& line) {
  bool written = false;
  for (FILE* f : {lmp->screen, lmp->logfile})
    if (f) {
      fprintf(f, "%s\n", line.c_str());
      fflush(f);
      written = true;
    }
  if (!written) fprintf(stderr, "%s\n", line.c_str());
}

inline std::string where(const char* file, int line) {
  return std::string(" (") + file + ":" + std::to_string(line) + ")";
}

// An error every rank finds (input checks before the first step): rank 0 writes it once, naming
// the caller's file and line, then LIGGGHTS' own orderly end (Error::done: the files closed,
// MPI_Finalize, exit 1). Not Error::all: LIGGGHTS 3.8's "tip of the day" (error_special.h) there
// prints a string it has freed, a garbage line after the message in 2 runs of 10.
[[noreturn]] inline void refuse(LAMMPS_NS::LAMMPS* lmp, const std::string& msg, const char* file = __builtin_FILE(),
                                int line = __builtin_LINE()) {
  MPI_Barrier(lmp->world);
  if (lmp->comm->me == 0) write_error_line(lmp, "ERROR: " + msg + where(file, line));
  if (lmp->universe->nworlds > 1) MPI_Abort(lmp->universe->uworld, 1);  // as Error::all does
  lmp->error->done();
  __builtin_unreachable();
}

// A stop found by one rank: its message once on that rank's screen and log, everything buffered
// flushed (MPI_Abort flushes nothing), then the abort. Not Error::one (a second copy of the line,
// and the freed "tip of the day").
[[noreturn]] inline void stop_here(LAMMPS_NS::LAMMPS* lmp, const std::string& msg, const char* file = __builtin_FILE(),
                                   int line = __builtin_LINE()) {
  write_error_line(lmp, "ERROR on proc " + std::to_string(lmp->comm->me) + ": " + msg + where(file, line));
  fflush(nullptr);
  MPI_Abort(lmp->world, 1);
  __builtin_unreachable();
}

}  // namespace fjl
