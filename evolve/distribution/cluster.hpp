#pragma once
// The ranks of an MPI job (mpirun -np N testbed train|experiment ...). Every rank runs the
// same deterministic training loop from the same config and state, so the algorithm's
// populations never travel; only game results do: each rank plays its share of every
// batch of games and the results are exchanged (GamePool). Rank 0 alone reads and writes
// the run directory and decides when to stop. Every wait is bounded by a timeout, after
// which the job stops with a message naming the silent rank (see README "Clusters").
// Without MPI (or with -np 1) there is no Cluster and nothing of this runs.
#include <memory>
#include <string>
#include <vector>

namespace testbed::run {

class Cluster {
 public:
  virtual ~Cluster() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool root() const { return rank() == 0; }
  // Rank 0's `text` on every rank (what the other ranks pass is ignored).
  virtual std::string broadcast(const std::string& text) = 0;
  // Every rank's `mine`, in rank order, on every rank.
  virtual std::vector<std::string> all_gather(const std::string& mine) = 0;
  // Stops the whole job at once with `code` (a rank that cannot go on).
  [[noreturn]] virtual void abort(int code) = 0;
  // How long rank 0 waits for another rank before the job stops (default 600 s); the
  // other ranks wait twice as long for rank 0.
  virtual void set_timeout(double seconds) = 0;
};

// Joins the MPI job this process was started in, or returns null when it was not started
// by an MPI launcher, when it is the only rank, or when the build has no MPI. Call once,
// before any thread starts. MPI is finalised when the Cluster is destroyed.
std::unique_ptr<Cluster> join_cluster(int* argc, char*** argv);
// Whether this build can run under MPI (for --help and the tests).
bool cluster_support();

}  // namespace testbed::run
