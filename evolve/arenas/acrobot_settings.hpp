#pragma once
// What an acrobot training run reads besides train.* and its learner's keys: the task
// (acrobot.*) and the point population of start states (fitness.*). Stored in
// TrainConfig::task_settings.
#include "sims/acrobot/params.hpp"

namespace testbed::run {

struct AcrobotFitness {
  int points = 60;           // P, besides the fixed hanging start
  int point_gap = 10;        // Pgap, replaced per generation with uniform probability
  bool competitive = false;  // false: seed 001 Eq. 2; true: SBB competitive sharing
  double alpha = 1.0;
};

struct AcrobotSettings {
  acrobot::Params params;
  AcrobotFitness fitness;
};

}  // namespace testbed::run
