#pragma once
// What the commands that train (train, experiment) share: the MPI flag and the stop
// signals.
#include <atomic>

#include "app/args.hpp"
#include "evolve/distribution/cluster.hpp"

namespace testbed::cli {

// --rank-timeout S: how long a rank waits for another before the job stops.
void add_rank_timeout_option(ArgParser& parser, run::Cluster* cluster);

// SIGINT and SIGTERM set the returned flag: the run stops at the end of its generation
// with a checkpoint.
const std::atomic<bool>* install_stop_signals();

}  // namespace testbed::cli
