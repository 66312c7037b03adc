// fjcalibrate's simulations in process groups that die with it (calibrate_process.h).
#include "calibrate_process.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

namespace fj::post {
namespace {

// ---- simulations in process groups that die with fjcalibrate
// Each simulation runs under a supervisor: a child that leads a new process group holding
// /bin/sh, mpirun and the LIGGGHTS ranks. The kernel sends it SIGTERM when fjcalibrate dies, by
// SIGKILL too (PR_SET_PDEATHSIG), and it then kills its whole group. SIGINT, SIGTERM and SIGHUP
// to fjcalibrate are forwarded to every running group before fjcalibrate ends by the same signal.
constexpr int kMaxGroups = 1024;
volatile sig_atomic_t g_groups[kMaxGroups];  // process group ids of running simulations, 0 = free

void kill_own_group(int) {
  kill(0, SIGKILL);  // the supervisor, sh, mpirun and the ranks
  _exit(137);
}

void forward_and_exit(int sig) {
  for (int i = 0; i < kMaxGroups; ++i)
    if (g_groups[i] > 0) kill(-static_cast<pid_t>(g_groups[i]), SIGKILL);
  signal(sig, SIG_DFL);
  raise(sig);
}

void on_signals(void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

// The supervisor, after fork: async-signal-safe calls only until exec.
[[noreturn]] void supervise(const char* cmd, pid_t parent) {
  setpgid(0, 0);
  close_range(3, ~0U, 0);  // no descriptor of fjcalibrate's (its --work lock) outlives it in a supervisor
  on_signals(kill_own_group);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) kill_own_group(0);  // fjcalibrate died before prctl
  const pid_t sh = fork();
  if (sh == 0) {
    on_signals(SIG_DFL);
    signal(SIGXFSZ, SIG_DFL);  // fjcalibrate ignores it (post/lib/output.h); LIGGGHTS gets the default
    execl("/bin/sh", "sh", "-c", cmd, static_cast<char*>(nullptr));
    _exit(127);
  }
  if (sh < 0) _exit(126);
  int status = 0;
  while (waitpid(sh, &status, 0) < 0 && errno == EINTR) {
  }
  _exit(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
}

void track_group(pid_t pgid, bool running) {
  for (int i = 0; i < kMaxGroups; ++i)
    if (g_groups[i] == (running ? 0 : pgid)) {
      g_groups[i] = running ? pgid : 0;
      return;
    }
}

}  // namespace

void forward_signals_to_simulations() { on_signals(forward_and_exit); }

pid_t start_group(const std::string& cmd) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) supervise(cmd.c_str(), parent);
  if (pid < 0) return -1;
  setpgid(pid, pid);  // also here: no window in which a forwarded signal misses the group
  track_group(pid, true);
  return pid;
}

int wait_group(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  kill(-pid, SIGKILL);  // anything the simulation left running in its group
  track_group(pid, false);
  return status;
}

}  // namespace fj::post
