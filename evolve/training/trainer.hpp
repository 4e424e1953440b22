#pragma once
// `testbed train`: the generation loop of any learner (SBB over one or two levels, NEAT,
// Sarsa; learner.hpp) on any registered task (training_task.hpp). The loop is here; the
// run directory's writing is run_directory.hpp's, and what a run tells as it goes
// (the progress line, generations.jsonl) reporters.hpp's. The run directory:
//   config.toml          the resolved config (every key the run read)
//   generations.jsonl    one line per generation
//   checkpoint.json      the whole run state after the last checkpointed generation
//   champions/phaseL-genGGGG.json   champion policy of each reporting point
//   champion.json        the final champion
//   summary.json         status, counts, protocol results, provenance
// Results depend only on the config (seed included), never on threads or interruptions.
#include <atomic>
#include <filesystem>
#include <string>

#include "evolve/distribution/cluster.hpp"

namespace testbed::run {

struct TrainOptions {
  std::filesystem::path dir;
  int threads = 1;
  // Stop, as an interrupt would, after this many generations of this invocation (0: no).
  long stop_after = 0;
  const std::atomic<bool>* interrupt = nullptr;  // set by SIGINT / SIGTERM
  bool quiet = false;
  // An MPI job's ranks (null: one process). On rank 0 train_new / train_resume work as
  // without it and send every other rank what it needs; the others call train_worker.
  Cluster* cluster = nullptr;
};

enum class TrainStatus { finished, stopped };

// Starts a run in options.dir, which must not exist yet; `config_toml` is the resolved
// config. Throws UserError for a bad config or an existing directory.
TrainStatus train_new(const std::string& config_toml, const TrainOptions& options);
// Continues the run in options.dir from its checkpoint.
TrainStatus train_resume(const TrainOptions& options);
// On a rank other than 0: takes part in the run rank 0 starts or resumes (it reads and
// writes no file; options.dir and options.quiet are ignored).
TrainStatus train_worker(const TrainOptions& options);

}  // namespace testbed::run
