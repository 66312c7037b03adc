// fjcalibrate's simulations as process groups that die with it (docs/fjcalibrate.md,
// "Simulations as processes"): each simulation runs under a supervisor that leads its own process
// group holding /bin/sh, mpirun and the LIGGGHTS ranks.
#pragma once

#include <sys/types.h>

#include <string>

namespace fj::post {

// Installs the handlers of SIGINT, SIGTERM and SIGHUP: forwarded to every running group (SIGKILL),
// then fjcalibrate ends by the same signal.
void forward_signals_to_simulations();
// Starts `cmd` (/bin/sh -c) under a supervisor leading its own process group, which the kernel
// tells to kill the group when fjcalibrate dies (PR_SET_PDEATHSIG); -1 when fork fails.
pid_t start_group(const std::string& cmd);
// Waits for the supervisor, then kills what is left in its group; the wait status.
int wait_group(pid_t pid);

}  // namespace fj::post
