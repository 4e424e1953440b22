// Cluster over MPI point-to-point messages. Every wait polls a non-blocking request and
// sleeps between polls: MPICH and OpenMPI busy-poll in blocking calls, which on a
// machine with as many ranks as cores would take a core from a rank still playing
// (specs/platform.md section 6), and a blocking call could not time out.
#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "evolve/distribution/cluster.hpp"
#include "evolve/distribution/rank_supervisor.hpp"

namespace testbed::run {

namespace {

enum Tag : int { kBroadcastSize = 11, kBroadcastData, kGatherSize, kGatherData };

// Whether a launcher (MPICH's Hydra, OpenMPI's ORTE, any PMIx one) started this process.
bool started_by_launcher() {
  for (const char* name : {"PMI_RANK", "PMI_SIZE", "OMPI_COMM_WORLD_SIZE", "PMIX_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

class MpiCluster final : public Cluster {
 public:
  MpiCluster(int rank, int size) : rank_(rank), size_(size) {}
  ~MpiCluster() override { MPI_Finalize(); }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void set_timeout(double seconds) override { timeout_s_ = seconds; }

  std::string broadcast(const std::string& text) override {
    if (root()) {
      for (int r = 1; r < size_; ++r) send(r, text, kBroadcastSize, kBroadcastData, "sending");
      return text;
    }
    return receive(0, kBroadcastSize, kBroadcastData, "waiting for rank 0");
  }

  std::vector<std::string> all_gather(const std::string& mine) override {
    std::vector<std::string> parts(static_cast<std::size_t>(size_));
    if (!root()) {
      send(0, mine, kGatherSize, kGatherData, "sending its results to");
      return unpack(receive(0, kBroadcastSize, kBroadcastData, "waiting for the results from"));
    }
    parts[0] = mine;
    for (int r = 1; r < size_; ++r)
      parts[static_cast<std::size_t>(r)] =
          receive(r, kGatherSize, kGatherData, "waiting for the results of");
    const std::string packed = pack(parts);
    for (int r = 1; r < size_; ++r) send(r, packed, kBroadcastSize, kBroadcastData, "sending");
    return parts;
  }

  [[noreturn]] void abort(int code) override {
    std::fflush(stdout);
    std::fflush(stderr);
    wait_until_read(1, std::chrono::seconds(1));
    wait_until_read(2, std::chrono::seconds(1));
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);  // MPI_Abort does not return; this keeps [[noreturn]] honest
  }

 private:
  void send(int peer, const std::string& data, int size_tag, int data_tag, const char* what) {
    const std::uint64_t n = data.size();
    MPI_Request req[2];
    MPI_Isend(&n, 1, MPI_UINT64_T, peer, size_tag, MPI_COMM_WORLD, &req[0]);
    MPI_Isend(data.data(), static_cast<int>(n), MPI_CHAR, peer, data_tag, MPI_COMM_WORLD, &req[1]);
    wait(req[0], peer, what);
    wait(req[1], peer, what);
  }

  std::string receive(int peer, int size_tag, int data_tag, const char* what) {
    std::uint64_t n = 0;
    MPI_Request req;
    MPI_Irecv(&n, 1, MPI_UINT64_T, peer, size_tag, MPI_COMM_WORLD, &req);
    wait(req, peer, what);
    std::string data(n, '\0');
    MPI_Irecv(data.data(), static_cast<int>(n), MPI_CHAR, peer, data_tag, MPI_COMM_WORLD, &req);
    wait(req, peer, what);
    return data;
  }

  void wait(MPI_Request& req, int peer, const char* what) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    // Rank 0 hears from every rank, so it is the one to name a silent one; the others
    // wait twice as long before they give up on rank 0.
    const double limit = root() ? timeout_s_ : 2 * timeout_s_;
    for (long polls = 0;; ++polls) {
      int done = 0;
      MPI_Test(&req, &done, MPI_STATUS_IGNORE);
      if (done) return;
      const double waited = std::chrono::duration<double>(clock::now() - start).count();
      if (waited > limit) {
        std::fprintf(stderr,
                     "testbed: error: rank %d of %d: no answer from rank %d for %.0f s (%s "
                     "rank %d); stopping the whole job. A run directory keeps the checkpoint of "
                     "its last finished generation: continue with --resume (raise the limit with "
                     "--rank-timeout).\n",
                     rank_, size_, peer, waited, what, peer);
        abort(4);
      }
      // Answers usually come within microseconds: poll hot for a moment, then nap.
      if (polls > 2000) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }

  // Parts framed by their sizes, so a worker can take the gathered results apart.
  static std::string pack(const std::vector<std::string>& parts) {
    std::string out;
    for (const std::string& p : parts) {
      const std::uint64_t n = p.size();
      out.append(reinterpret_cast<const char*>(&n), sizeof n);
      out += p;
    }
    return out;
  }

  std::vector<std::string> unpack(const std::string& packed) const {
    std::vector<std::string> parts;
    std::size_t at = 0;
    while (at + sizeof(std::uint64_t) <= packed.size()) {
      std::uint64_t n = 0;
      packed.copy(reinterpret_cast<char*>(&n), sizeof n, at);
      at += sizeof n;
      parts.push_back(packed.substr(at, n));
      at += n;
    }
    return parts;
  }

  int rank_, size_;
  double timeout_s_ = 600.0;
};

}  // namespace

bool cluster_support() { return true; }

std::unique_ptr<Cluster> join_cluster(int* argc, char*** argv) {
  if (!started_by_launcher()) return nullptr;
  supervise_rank(*argc, *argv);  // from here on this is the worker
  int provided = 0;
  // Only the main thread calls MPI; game threads never do.
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size == 1) {
    MPI_Finalize();  // -np 1 runs exactly as without mpirun
    return nullptr;
  }
  return std::make_unique<MpiCluster>(rank, size);
}

}  // namespace testbed::run
