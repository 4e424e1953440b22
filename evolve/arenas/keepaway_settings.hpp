#pragma once
// What a keepaway training run reads besides train.* and its learner's keys: the task
// (keepaway.*), the fitness (fitness.*: seed 000's game history and SBB's sharing) and the
// champion protocol (protocol.*). Stored in TrainConfig::task_settings.
#include <vector>

#include "evolve/sbb/sharing.hpp"
#include "sims/keepaway/params.hpp"

namespace testbed::run {

struct KeepawayFitness {
  int games = 10;       // P: games per host per generation
  int history = 100;    // Phist
  bool sliding = true;  // history_mode: "sliding" (seed 000) or "fill" (Kelly's later code)
  bool sharing = true;  // phase 1; phase 2 uses the plain mean (seed 000) ...
  bool sharing_both_phases = false;  // ... unless sharing_phases = "both" (seed 000's remark)
  sbb::SharingOptions share;
};

struct Protocol {
  std::vector<double> report_at{1, 125, 250};    // generations of each phase
  int host_games = 100;                          // every host, at a reporting point
  int test_games = 1000;                         // the best of them
  std::vector<double> other_fields{15, 25, 30};  // final champion, no retraining
};

struct KeepawaySettings {
  keepaway::Params params;
  KeepawayFitness fitness;
  Protocol protocol;
};

}  // namespace testbed::run
