// Keepaway's registration for training: its keys, arena, Sarsa coding and the experiment
// planner's protocol overrides.
#include <algorithm>
#include <cmath>

#include "core/config.hpp"
#include "core/error.hpp"
#include "evolve/arenas/keepaway_arena.hpp"
#include "evolve/experiment/experiment.hpp"
#include "evolve/sarsa/sarsa_settings.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/training_learner.hpp"
#include "evolve/training/training_task.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/state_vars.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed::run {

namespace {

// The sharing keys are for learners whose fitness_sharing they are (SBB; NEAT shares
// fitness within its species).
void read_fitness(ConfigReader& c, KeepawayFitness& f, bool sharing_keys) {
  f.games = static_cast<int>(c.integer("fitness.games", f.games, 1, 100000));
  f.history = static_cast<int>(c.integer("fitness.history", f.history, 1, 1000000));
  if (f.history < f.games)
    throw ConfigError("fitness.history = " + std::to_string(f.history) +
                      " must be at least fitness.games = " + std::to_string(f.games));
  f.sliding = c.choice("fitness.history_mode", "sliding", {"sliding", "fill"}) == "sliding";
  f.sharing = sharing_keys && c.boolean("fitness.sharing", f.sharing);
  if (!sharing_keys) return;
  // Seed 000 shares in phase 1 only; sharing in both phases "did not reach this level of
  // performance or consistency" (its section 5), the configuration that remark compares.
  if (!f.sharing && c.given("fitness.sharing_phases"))
    throw ConfigError("fitness.sharing_phases applies only with fitness.sharing = true");
  f.sharing_both_phases = c.choice("fitness.sharing_phases", "first", {"first", "both"}) == "both";
  c.omit_when_default("fitness.sharing_phases", std::string("first"));
  f.share.squared_distance =
      c.choice("fitness.sharing_distance", "rms", {"rms", "squared"}) == "squared";
  f.share.include_self = c.boolean("fitness.share_include_self", f.share.include_self);
  f.share.floor = c.real("fitness.share_floor_s", f.share.floor, 1e-9, 1e9);
}

void read_protocol(ConfigReader& c, Protocol& p) {
  p.report_at = c.reals("protocol.report_at", p.report_at, 1, 1000000, 0);
  for (double g : p.report_at)
    if (g != std::floor(g))
      throw ConfigError("protocol.report_at: generations must be whole numbers");
  p.host_games = static_cast<int>(c.integer("protocol.host_games", p.host_games, 1, 1000000));
  p.test_games = static_cast<int>(c.integer("protocol.test_games", p.test_games, 1, 100000000));
  p.other_fields = c.reals("protocol.other_fields", p.other_fields, 5, 100, 0);
}

void read_config(ConfigReader& c, TrainConfig& t) {
  KeepawaySettings s;
  s.params = keepaway::read_params(c);
  if (t.learner->scored_population) read_fitness(c, s.fitness, t.learner->fitness_sharing);
  read_protocol(c, s.protocol);
  t.task_settings = std::move(s);
}

std::unique_ptr<Arena> make_arena(const TrainConfig& t, int threads) {
  const auto& s = t.settings<KeepawaySettings>();
  return std::make_unique<KeepawayArena>(s.params, s.fitness, s.protocol, t.seed, threads);
}

// The framework learner's coding ([FW] LinearSarsaAgent.cc): one-dimensional tilings of
// every state variable, one value function shared by the keepers.
SarsaCoding sarsa_coding(const TrainConfig& t, const SarsaSettings& sarsa) {
  const keepaway::Params& p = t.settings<KeepawaySettings>().params;
  return SarsaCoding{sarsa::TileCoder::one_dimensional(keepaway::tile_widths(p),
                                                       sarsa.params.tilings,
                                                       sarsa.params.memory_bits),
                     p.keepers, SarsaLearner::Convergence{}};
}

void apply_tests(Config& config, const ExperimentTests& tests, const std::string& from) {
  if (tests.report_at) config.set("protocol.report_at=" + toml_array(*tests.report_at), from);
  if (tests.host_games)
    config.set("protocol.host_games=" + std::to_string(*tests.host_games), from);
  if (tests.test_games)
    config.set("protocol.test_games=" + std::to_string(*tests.test_games), from);
  if (tests.other_fields)
    config.set("protocol.other_fields=" + toml_array(*tests.other_fields), from);
}

void scale_protocol(Config& config, const TrainConfig& t, double scale, const std::string& why) {
  const Protocol& p = t.settings<KeepawaySettings>().protocol;
  std::vector<double> at;
  for (double g : p.report_at) at.push_back(scaled_count(g, scale));
  at.erase(std::unique(at.begin(), at.end()), at.end());
  config.set("protocol.report_at=" + toml_array(at), why);
  config.set("protocol.host_games=" + std::to_string(scaled_count(p.host_games, scale)), why);
  config.set("protocol.test_games=" + std::to_string(scaled_count(p.test_games, scale)), why);
}

}  // namespace

const TrainingTask kKeepawayTraining{.name = "keepaway",
                                     .id = kKeepawayTaskId,
                                     .angle_inputs = false,
                                     .read_config = read_config,
                                     .read_sarsa_config = nullptr,
                                     .make_arena = make_arena,
                                     .sarsa_coding = sarsa_coding,
                                     .apply_tests = apply_tests,
                                     .test_baselines = keepaway::kBaselines.names(),
                                     .scale_protocol = scale_protocol};

}  // namespace testbed::run
