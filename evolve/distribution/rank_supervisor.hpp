#pragma once
// A rank that dies by a signal (SIGKILL, the OOM killer, a crash) cannot say so itself,
// and launchers such as MPICH's Hydra kill the other ranks at once and name only a PID
// (often another rank's). So under a launcher each rank forks: the child is the MPI
// process and does the work; the parent, the process the launcher started, waits for it,
// forwards the stop signals to it, and when it dies by a signal says which rank it was,
// how it died and how to continue, then exits so that the launcher stops the job.
#include <chrono>

namespace testbed::run {

// Waits (up to `limit`) until the launcher has read everything this process wrote to
// `fd`: a launcher forwards a rank's output from a pipe and can end the job before it
// has read the message that says why (not a pipe: no wait).
void wait_until_read(int fd, std::chrono::milliseconds limit);

// Returns in the child (the worker, which dies with its parent); never returns in the
// parent. Call before MPI is initialised and before any thread starts.
void supervise_rank(int argc, char** argv);

}  // namespace testbed::run
