// Built when MPI is not found (or TESTBED_MPI=OFF): every process is a single rank.
#include "evolve/distribution/cluster.hpp"

namespace testbed::run {

bool cluster_support() { return false; }

std::unique_ptr<Cluster> join_cluster(int*, char***) { return nullptr; }

}  // namespace testbed::run
