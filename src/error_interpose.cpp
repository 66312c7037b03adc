// liggghts-fj's own LAMMPS_NS::Error::one, all, fix_error, compute_error, universe_one and
// universe_all. The executable's
// definitions take the place of libliggghts' (the library calls them through its PLT; a test,
// tests/error_paths.sh, fails if that ever stops being so). They write what LIGGGHTS 3.8 writes,
// without its "tip of the day" (error_special.h builds the line in a local string and prints it
// after freeing it: garbage after the message in about 2 runs of 10), and Error::one writes the
// log too and flushes every stream before the abort (MPI_Abort flushes nothing).
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#pragma GCC visibility push(default)
#include "compute.h"
#include "error.h"
#include "fix.h"
#include "output.h"
#include "universe.h"

using namespace LAMMPS_NS;

namespace {

// LIGGGHTS' end of an error every rank finds: the world's files closed, MPI_Finalize, exit 1
// (MPI_Abort with several partitions), as its Error::all.
[[noreturn]] void end_world(Output*& output, FILE* screen, FILE* logfile, Universe* universe) {
  delete output;
  output = nullptr;
  if (screen && screen != stdout) fclose(screen);
  if (logfile) fclose(logfile);
  if (universe->nworlds > 1) MPI_Abort(universe->uworld, 1);
  MPI_Finalize();
  exit(1);
}

// The line on each of rank 0's sinks, or stderr when it has neither.
void print_everywhere(FILE* screen, FILE* logfile, const char* line) {
  for (FILE* f : {screen, logfile})
    if (f) fputs(line, f);
  if (!screen && !logfile) fputs(line, stderr);
}

}  // namespace

void Error::universe_all(const char* file, int line, const char* str) {
  MPI_Barrier(universe->uworld);
  if (universe->me == 0) {
    char text[4096];
    snprintf(text, sizeof text, "ERROR: %s (%s:%d)\n", str, file, line);
    print_everywhere(universe->uscreen, universe->ulogfile, text);
  }
  delete output;
  output = nullptr;
  if (universe->nworlds > 1) {
    if (screen && screen != stdout) fclose(screen);
    if (logfile) fclose(logfile);
  }
  if (universe->ulogfile) fclose(universe->ulogfile);
  MPI_Finalize();
  exit(1);
}

void Error::universe_one(const char* file, int line, const char* str) {
  if (universe->uscreen) fprintf(universe->uscreen, "ERROR on proc %d: %s (%s:%d)\n", universe->me, str, file, line);
  else fprintf(stderr, "ERROR on proc %d: %s (%s:%d)\n", universe->me, str, file, line);
  fflush(nullptr);
  MPI_Abort(universe->uworld, 1);
  exit(1);  // (MPI_Abort does not return)
}

void Error::one(const char* file, int line, const char* str) {
  int me = 0;
  MPI_Comm_rank(world, &me);
  for (FILE* f : {screen, logfile})
    if (f) fprintf(f, "ERROR on proc %d: %s (%s:%d)\n", me, str, file, line);
  if (!screen && !logfile) fprintf(stderr, "ERROR on proc %d: %s (%s:%d)\n", me, str, file, line);
  if (universe->nworlds > 1 && universe->uscreen)
    fprintf(universe->uscreen, "ERROR on proc %d: %s (%s:%d)\n", universe->me, str, file, line);
  fflush(nullptr);
  MPI_Abort(world, 1);
  exit(1);  // (MPI_Abort does not return)
}

void Error::all(const char* file, int line, const char* str) {
  MPI_Barrier(world);
  int me = 0;
  MPI_Comm_rank(world, &me);
  if (me == 0) {
    char text[4096];
    snprintf(text, sizeof text, "ERROR: %s (%s:%d)\n", str, file, line);
    print_everywhere(screen, logfile, text);
  }
  end_world(output, screen, logfile, universe);
}

void Error::fix_error(const char* file, int line, Fix* fix, const char* str) {
  fix_error(file, line, fix, fix->style, str);
}

void Error::fix_error(const char* file, int line, Fix* fix, const char* style, const char* str) {
  MPI_Barrier(world);
  int me = 0;
  MPI_Comm_rank(world, &me);
  if (me == 0) {
    char text[4096];
    if (strlen(str) > 2) snprintf(text, sizeof text, "ERROR: Fix %s (id %s): %s (%s:%d)\n", style, fix->id, str, file, line);
    else snprintf(text, sizeof text, "ERROR: Illegal fix %s (id %s) command (%s:%d)\n", style, fix->id, file, line);
    print_everywhere(screen, logfile, text);
  }
  end_world(output, screen, logfile, universe);
}

void Error::compute_error(const char* file, int line, Compute* compute, const char* str) {
  MPI_Barrier(world);
  int me = 0;
  MPI_Comm_rank(world, &me);
  if (me == 0) {
    char text[4096];
    if (strlen(str) > 2)
      snprintf(text, sizeof text, "ERROR: Compute %s (id %s): %s (%s:%d)\n", compute->style, compute->id, str, file, line);
    else snprintf(text, sizeof text, "ERROR: Illegal compute %s (id %s) command (%s:%d)\n", compute->style, compute->id, file, line);
    print_everywhere(screen, logfile, text);
  }
  end_world(output, screen, logfile, universe);
}
#pragma GCC visibility pop
