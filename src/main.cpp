// liggghts-fj: the installed LIGGGHTS 3.8.0 plus liggghts-fj's styles.
#include <mpi.h>

#include <csignal>
#include <cstdio>
#include <cstring>

#include "input.h"
#include "lammps.h"
#include "register_styles.h"
#include "signal_handling.h"

// Whether every line LIGGGHTS wrote to the log reached the file (nullptr: no log).
bool log_written(FILE* log) { return !log || (std::fflush(log) == 0 && !std::ferror(log)); }

int main(int argc, char** argv) {
  // same signal handling as LIGGGHTS' own main (write_restart_on_signal, clean quit)
  struct sigaction int_action {}, usr1_action {};
  int_action.sa_handler = LAMMPS_NS::SignalHandler::int_handler;
  sigaction(SIGINT, &int_action, nullptr);
  sigaction(SIGTERM, &int_action, nullptr);
  usr1_action.sa_handler = LAMMPS_NS::SignalHandler::usr1_handler;
  sigaction(SIGUSR1, &usr1_action, nullptr);
  // a file-size limit (ulimit -f) fails a write with EFBIG, which the writers check and report,
  // instead of killing the run with SIGXFSZ (as fjpost, fj_pack and fjcalibrate do)
  std::signal(SIGXFSZ, SIG_IGN);

  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  for (int k = 1; k < argc; ++k)
    if ((!strcmp(argv[k], "-h") || !strcmp(argv[k], "-help")) && rank == 0)
      printf("%s\n", fjl::styles_help().c_str());

  LAMMPS_NS::LAMMPS* lammps = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  fjl::register_styles(lammps);
  lammps->input->file();
  const bool log_whole = log_written(lammps->logfile);
  delete lammps;
  const bool screen_whole = std::fflush(stdout) == 0 && !std::ferror(stdout);
  if (!log_whole || !screen_whole)
    std::fprintf(stderr, "liggghts-fj: the %s could not be written whole (a full disk or a file-size limit); "
                 "the run itself ended\n", !log_whole ? "log file" : "screen output");
  MPI_Finalize();
  return log_whole && screen_whole ? 0 : 1;
}
