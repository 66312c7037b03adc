// liggghts-fj: the installed LIGGGHTS 3.8.0 plus liggghts-fj's styles.
#include <mpi.h>

#include <csignal>
#include <cstdio>
#include <cstring>

#include "input.h"
#include "lammps.h"
#include "register_styles.h"
#include "signal_handling.h"

// Every MPI_Abort (LIGGGHTS' Error::one, the add-on's stops) first flushes every open stream: a
// redirected screen and the log keep what was written before it (MPI_Abort flushes nothing).
extern "C" __attribute__((visibility("default"))) int MPI_Abort(MPI_Comm comm, int code) {
  std::fflush(nullptr);
  return PMPI_Abort(comm, code);
}

volatile std::sig_atomic_t file_size_limit_hit = 0;
void remember_file_size_limit(int) { file_size_limit_hit = 1; }

// Whether every line LIGGGHTS wrote to the log reached the file (nullptr: no log).
bool log_written(FILE* log) { return !log || (std::fflush(log) == 0 && !std::ferror(log)); }

int main(int argc, char** argv) {
  setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);  // a redirected screen gets each line as it is written
  // same signal handling as LIGGGHTS' own main (write_restart_on_signal, clean quit)
  struct sigaction int_action {}, usr1_action {};
  int_action.sa_handler = LAMMPS_NS::SignalHandler::int_handler;
  sigaction(SIGINT, &int_action, nullptr);
  sigaction(SIGTERM, &int_action, nullptr);
  usr1_action.sa_handler = LAMMPS_NS::SignalHandler::usr1_handler;
  sigaction(SIGUSR1, &usr1_action, nullptr);
  // a file-size limit (ulimit -f) fails a write with EFBIG, which the add-on's writers check and
  // report, instead of killing the run with SIGXFSZ (as fjpost, fj_pack and fjcalibrate do); LIGGGHTS'
  // own writers (dump, write_restart, fix print) do not check theirs: the signal is remembered and
  // the run's end says a file was cut short, exit 1
  struct sigaction xfsz_action {};
  xfsz_action.sa_handler = remember_file_size_limit;
  sigaction(SIGXFSZ, &xfsz_action, nullptr);

  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  for (int k = 1; k < argc; ++k)
    if ((!strcmp(argv[k], "-h") || !strcmp(argv[k], "-help")) && rank == 0)
      printf("%s\n", fjl::styles_help().c_str());

  LAMMPS_NS::LAMMPS* lammps = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  fjl::register_styles(lammps);
  // the log line by line too, so that what a rank killed by another's abort had written survives
  // (after a flush glibc switches the mode of an open stream; LAMMPS wrote its header already)
  if (lammps->logfile && std::fflush(lammps->logfile) == 0) setvbuf(lammps->logfile, nullptr, _IOLBF, BUFSIZ);
  lammps->input->file();
  const bool log_whole = log_written(lammps->logfile);
  delete lammps;
  const bool screen_whole = std::fflush(stdout) == 0 && !std::ferror(stdout);
  if (!log_whole || !screen_whole)
    std::fprintf(stderr, "liggghts-fj: the %s could not be written whole (a full disk or a file-size limit); "
                 "the run itself ended\n", !log_whole ? "log file" : "screen output");
  if (file_size_limit_hit)
    std::fprintf(stderr, "liggghts-fj: a file reached the file-size limit (ulimit -f): dumps, restart files "
                 "and series written in this run may be cut short; the run itself ended\n");
  MPI_Finalize();
  return log_whole && screen_whole && !file_size_limit_hit ? 0 : 1;
}
