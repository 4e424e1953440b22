#pragma once
// What a training run carries from one generation to the next, and its checkpoint file.
// Random streams are derived from (seed, purpose, level, generation, ...) rather than
// drawn from one carried generator, so this state plus the config is all a resumed run
// needs to continue exactly as an uninterrupted one.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/json_file.hpp"

namespace testbed::run {

struct Counters {
  long games = 0;
  std::int64_t decisions = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;  // reported only; never feeds back into the run
};

struct RunState {
  int level = 0;       // the level being evolved
  int generation = 0;  // its last completed generation (0: not started)
  bool finished = false;
  Counters counters;
  Json learner = Json::object();  // the algorithm's populations (Learner::save)
  Json arena = Json::object();    // the arena's own state (Arena::save)
  Json reports = Json::array();   // champion protocol results so far
};

inline constexpr int kCheckpointVersion = 1;

// `config_hash` ties the checkpoint to its run's config.
void save_checkpoint(const std::filesystem::path& file, const RunState& s,
                     const std::string& config_hash);
// Checks the format, the hash and the run's own fields; the learner and the arena
// validate their parts when they load them. Errors name the file.
RunState load_checkpoint(const std::filesystem::path& file, const std::string& config_hash);
// The same checks on a checkpoint document already read; `source` names it in errors.
RunState checkpoint_state(const Json& doc, const std::string& source,
                          const std::string& config_hash);

}  // namespace testbed::run
