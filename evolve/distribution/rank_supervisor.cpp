#include "evolve/distribution/rank_supervisor.hpp"

#include <sys/ioctl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <thread>

namespace testbed::run {

namespace {

volatile std::sig_atomic_t worker_pid = 0;

void forward(int signal) {
  if (worker_pid > 0) ::kill(worker_pid, signal);
}

const char* launcher_env(std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (const char* v = std::getenv(name)) return v;
  return "?";
}

// What to run to continue: the run directory is the argument of --out or --resume.
std::string how_to_continue(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "experiment")
    return "run the same testbed experiment command again: it resumes every unfinished run";
  for (int i = 2; i + 1 < argc; ++i)
    if (std::string_view(argv[i]) == "--out" || std::string_view(argv[i]) == "--resume")
      return std::string("continue it with: testbed train --resume ") + argv[i + 1];
  return "continue it with: testbed train --resume DIR (the run directory printed at its start)";
}

}  // namespace

// Waits (up to `limit`) until the launcher has read everything this process wrote to
// `fd`. A launcher forwards a rank's output from a pipe, and on MPI_Abort Hydra can tear
// the job down before it reads the pipe: the error saying why the job stopped was lost
// about once in 150 aborts on a loaded machine. Not a pipe (a file, a terminal): no wait.
void wait_until_read(int fd, std::chrono::milliseconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  int unread = 0;
  while (::ioctl(fd, FIONREAD, &unread) == 0 && unread > 0 &&
         std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

void supervise_rank(int argc, char** argv) {
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) return;  // no supervisor then: the job runs, unnamed deaths as before
  if (child == 0) {
    // The worker must not outlive the process the launcher knows (it kills that one).
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) std::_Exit(137);
    return;
  }
  worker_pid = child;
  struct sigaction sa {};
  sa.sa_handler = forward;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2}) ::sigaction(s, &sa, nullptr);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0)
    if (errno != EINTR) std::_Exit(70);
  if (WIFEXITED(status)) std::_Exit(WEXITSTATUS(status));
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : SIGKILL;
  std::fprintf(stderr,
               "testbed: error: MPI rank %s of %s (PID %d) was killed by signal %d (%s%s); the "
               "whole job stops. The run directory keeps the checkpoint of its last finished "
               "generation: %s (under mpiexec or as one process).\n",
               launcher_env({"PMI_RANK", "OMPI_COMM_WORLD_RANK", "PMIX_RANK"}),
               launcher_env({"PMI_SIZE", "OMPI_COMM_WORLD_SIZE", "PMIX_SIZE"}),
               static_cast<int>(child), sig, strsignal(sig),
               sig == SIGKILL ? ": by a user, or the kernel's out-of-memory killer" : "",
               how_to_continue(argc, argv).c_str());
  std::fflush(stderr);
  wait_until_read(2, std::chrono::seconds(1));
  std::_Exit(128 + sig);
}

}  // namespace testbed::run
