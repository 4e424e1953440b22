// The experiment configs hold the seeds' parameters, and impossible parameters are
// rejected with the key named.
#include "evolve/training/train_config.hpp"

#include <gtest/gtest.h>

#include "core/config.hpp"
#include "core/error.hpp"
#include "evolve/arenas/acrobot_settings.hpp"
#include "evolve/arenas/keepaway_settings.hpp"
#include "evolve/neat/params.hpp"
#include "evolve/sarsa/sarsa_settings.hpp"
#include "evolve/sbb/params.hpp"
#include "evolve/training/training_learner.hpp"
#include "evolve/training/training_task.hpp"
#include "sims/doublepole/params.hpp"

namespace testbed::run {
namespace {

TrainConfig load(const std::string& name, const std::string& folder = "experiments") {
  const Config c = Config::load(std::string(TESTBED_SOURCE_DIR) + "/assets/" + folder + "/" + name);
  ConfigReader r(c);
  TrainConfig t = read_train_config(r);
  r.finish();
  return t;
}

// The NEAT paper's two double-pole variants (docs/doublepole.md): 150 genomes with
// velocities, 1 000 without, one output setting one of 101 pushes, the bias sensor at 0.5.
TEST(ExperimentConfigs, DoublePoleConfigsAreTheNeatPapers) {
  const TrainConfig v = load("neat-velocity.toml", "doublepole");
  EXPECT_EQ(v.task->name, "doublepole");
  EXPECT_EQ(v.learner_params<neat::Params>().population, 150);
  EXPECT_TRUE(v.learner_params<neat::Params>().level_output);
  EXPECT_DOUBLE_EQ(v.learner_params<neat::Params>().bias_input, 0.5);  // NEAT 1.2.1's pole code
  EXPECT_EQ(v.settings<doublepole::Params>().force_levels, 101);
  EXPECT_TRUE(v.settings<doublepole::Params>().velocities);
  EXPECT_EQ(v.settings<doublepole::Params>().max_decisions, 100000);
  const TrainConfig nv = load("neat-no-velocity.toml", "doublepole");
  EXPECT_EQ(nv.learner_params<neat::Params>().population, 1000);
  EXPECT_DOUBLE_EQ(nv.learner_params<neat::Params>().c3, 3.0);
  EXPECT_DOUBLE_EQ(nv.learner_params<neat::Params>().compat_threshold, 4.0);
  EXPECT_DOUBLE_EQ(nv.learner_params<neat::Params>().bias_input, 0.5);
  EXPECT_FALSE(nv.settings<doublepole::Params>().velocities);
  EXPECT_EQ(nv.settings<doublepole::Params>().max_decisions, 1000);
}

TEST(ExperimentConfigs, KeepawaySbbIsSeed000Table1) {
  const TrainConfig t = load("keepaway-sbb.toml");
  EXPECT_EQ(t.task->name, "keepaway");
  EXPECT_EQ(t.levels, 2);
  EXPECT_EQ(t.generations, 250);
  EXPECT_EQ(t.learner_params<sbb::Params>().max_team_size, 15);
  EXPECT_EQ(t.learner_params<sbb::Params>().hosts, 80);
  EXPECT_EQ(t.learner_params<sbb::Params>().gap, 40);
  EXPECT_EQ(t.settings<KeepawaySettings>().fitness.games, 10);
  EXPECT_EQ(t.settings<KeepawaySettings>().fitness.history, 100);
  EXPECT_TRUE(t.settings<KeepawaySettings>().fitness.sharing);
  EXPECT_DOUBLE_EQ(t.learner_params<sbb::Params>().pmd, 0.7);
  EXPECT_DOUBLE_EQ(t.learner_params<sbb::Params>().pma, 0.7);
  EXPECT_DOUBLE_EQ(t.learner_params<sbb::Params>().pmm, 0.2);
  EXPECT_DOUBLE_EQ(t.learner_params<sbb::Params>().pmn, 0.1);
  EXPECT_DOUBLE_EQ(t.learner_params<sbb::Params>().program.p_delete, 0.5);
  EXPECT_DOUBLE_EQ(t.learner_params<sbb::Params>().program.p_add, 0.5);
  EXPECT_DOUBLE_EQ(t.learner_params<sbb::Params>().program.p_mutate, 1.0);
  EXPECT_DOUBLE_EQ(t.learner_params<sbb::Params>().program.p_swap, 1.0);
  EXPECT_EQ(t.learner_params<sbb::Params>().registers, 8);
  EXPECT_EQ(t.learner_params<sbb::Params>().program.max_size, 48);
  EXPECT_EQ(t.settings<KeepawaySettings>().protocol.report_at, (std::vector<double>{1, 125, 250}));
  EXPECT_EQ(t.settings<KeepawaySettings>().protocol.host_games, 100);
  EXPECT_EQ(t.settings<KeepawaySettings>().protocol.test_games, 1000);
  EXPECT_EQ(t.settings<KeepawaySettings>().protocol.other_fields,
            (std::vector<double>{15, 25, 30}));
  EXPECT_EQ(t.settings<KeepawaySettings>().params.keepers, 3);
  EXPECT_EQ(t.settings<KeepawaySettings>().params.length, 20.0);
}

TEST(ExperimentConfigs, NoDiversityDiffersOnlyInSharing) {
  const TrainConfig a = load("keepaway-sbb.toml"), b = load("keepaway-sbb-nodiversity.toml");
  EXPECT_FALSE(b.settings<KeepawaySettings>().fitness.sharing);
  EXPECT_EQ(a.learner_params<sbb::Params>().hosts, b.learner_params<sbb::Params>().hosts);
  EXPECT_EQ(a.generations, b.generations);
  EXPECT_EQ(a.settings<KeepawaySettings>().fitness.games,
            b.settings<KeepawaySettings>().fitness.games);
}

TEST(ExperimentConfigs, AcrobotConfigsAreSeed001TableIII) {
  for (int c : {1, 2}) {
    const TrainConfig t = load("acrobot-sbb-case" + std::to_string(c) + ".toml");
    EXPECT_EQ(t.task->name, "acrobot");
    EXPECT_EQ(t.generations, 50);
    EXPECT_EQ(t.levels, 2);
    EXPECT_EQ(t.learner_params<sbb::Params>().hosts, 120);
    EXPECT_EQ(t.learner_params<sbb::Params>().gap, 60);
    EXPECT_EQ(t.learner_params<sbb::Params>().max_team_size, 10);
    EXPECT_EQ(t.settings<AcrobotSettings>().fitness.points, 60);
    EXPECT_EQ(t.settings<AcrobotSettings>().fitness.point_gap, 10);
    EXPECT_FALSE(t.settings<AcrobotSettings>().fitness.competitive);
    EXPECT_EQ(t.decision_budget, 1000000000);
    EXPECT_EQ(t.settings<AcrobotSettings>().params.case_id, c);
    EXPECT_EQ(t.settings<AcrobotSettings>().params.engine, acrobot::EngineKind::ode);
    EXPECT_EQ(t.settings<AcrobotSettings>().params.max_decisions, 1000);
  }
}

TEST(ExperimentConfigs, NeatConfigsAreSeed001TableIIAndTheKeepawayBudget) {
  for (int c : {1, 2}) {
    const TrainConfig t = load("acrobot-neat-case" + std::to_string(c) + ".toml");
    EXPECT_EQ(t.learner->name, "neat");
    EXPECT_EQ(t.generations, 94);
    EXPECT_EQ(t.learner_params<neat::Params>().population, 150);
    EXPECT_DOUBLE_EQ(t.learner_params<neat::Params>().c1, 1.0);
    EXPECT_DOUBLE_EQ(t.learner_params<neat::Params>().c2, 1.0);
    EXPECT_DOUBLE_EQ(t.learner_params<neat::Params>().c3, 0.4);
    EXPECT_DOUBLE_EQ(t.learner_params<neat::Params>().compat_threshold, 3.0);
    EXPECT_EQ(t.settings<AcrobotSettings>().params.case_id, c);
    EXPECT_EQ(t.settings<AcrobotSettings>().fitness.points, 60);
  }
  const TrainConfig k = load("keepaway-neat.toml");
  // 150 genomes x 40 games x 55 generations = 330 000 episodes (seed 000's account of NEAT).
  EXPECT_EQ(k.learner_params<neat::Params>().population * k.settings<KeepawaySettings>().fitness.games * k.generations,
            330000);
}

TEST(ExperimentConfigs, SarsaConfigsAreTheFrameworkLearner) {
  for (const char* name : {"keepaway-sarsa.toml", "quick-sarsa.toml"}) {
    const TrainConfig t = load(name);
    EXPECT_EQ(t.learner->name, "sarsa");
    EXPECT_DOUBLE_EQ(t.learner_params<SarsaSettings>().params.alpha, 0.125);
    EXPECT_DOUBLE_EQ(t.learner_params<SarsaSettings>().params.gamma, 1.0);
    EXPECT_DOUBLE_EQ(t.learner_params<SarsaSettings>().params.lambda, 0.0);
    EXPECT_DOUBLE_EQ(t.learner_params<SarsaSettings>().params.epsilon, 0.01);
    EXPECT_EQ(t.learner_params<SarsaSettings>().params.tilings, 32);
    EXPECT_EQ(t.learner_params<SarsaSettings>().params.memory_bits, 20);
    EXPECT_FALSE(t.learner_params<SarsaSettings>().params.shared);
  }
}

TEST(ExperimentConfigs, AcrobotSarsaConfigsAreSuttonAndBartos) {
  for (int c : {1, 2}) {
    const TrainConfig t = load("acrobot-sarsa-case" + std::to_string(c) + ".toml");
    EXPECT_EQ(t.learner->name, "sarsa");
    EXPECT_DOUBLE_EQ(t.learner_params<SarsaSettings>().params.alpha * 48, 0.2);
    EXPECT_DOUBLE_EQ(t.learner_params<SarsaSettings>().params.lambda, 0.9);
    EXPECT_DOUBLE_EQ(t.learner_params<SarsaSettings>().params.epsilon, 0.0);
    EXPECT_DOUBLE_EQ(t.learner_params<SarsaSettings>().converge_tolerance, 0.1);
    EXPECT_EQ(t.learner_params<SarsaSettings>().converge_episodes, 50);
    EXPECT_EQ(t.settings<AcrobotSettings>().params.case_id, c);
  }
}

TEST(ExperimentConfigs, QuickIsAKeepawayRun) {
  const TrainConfig t = load("quick.toml");
  EXPECT_EQ(t.task->name, "keepaway");
  EXPECT_EQ(t.levels, 2);
}

void expect_rejected(const std::string& text, const std::string& expect,
                     ConfigSource source = ConfigSource::user) {
  const Config c = Config::parse(text, "test.toml");
  ConfigReader r(c);
  try {
    read_train_config(r, source);
    r.finish();
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
  }
}

TEST(TrainConfig, ImpossibleParametersNameTheirKey) {
  expect_rejected("[sbb]\nhosts = 10\ngap = 10\n",
                  "sbb.gap = 10 must be smaller than sbb.hosts = 10");
  expect_rejected("[sbb]\nmax_team_size = 1\n", "sbb.max_team_size");
  expect_rejected("[sbb]\nmax_team_size = 4\ninit_max_team_size = 5\n",
                  "sbb.init_max_team_size = 5 must be at most");
  expect_rejected("[sbb]\npmm = 0\n", "sbb.pmm must be in (0, 1]");
  expect_rejected("[sbb]\np_mutate = 0\n", "sbb.p_mutate must be in (0, 1]");
  expect_rejected("[sbb]\nregisters = 9\n", "sbb.registers");
  expect_rejected("[fitness]\ngames = 0\n", "fitness.games");
  expect_rejected("[fitness]\nhistory_mode = 'lifo'\n", "fitness.history_mode");
  expect_rejected("[train]\ntask = 'acrobot'\n[fitness]\npoints = 5\npoint_gap = 6\n",
                  "fitness.point_gap = 6");
  expect_rejected("[train]\ntask = 'chess'\n", "train.task");
  expect_rejected("[protocol]\nreport_at = [1.5]\n", "protocol.report_at");
  expect_rejected("[protocol]\nother_fields = [3]\n", "protocol.other_fields");
  expect_rejected("[train]\ntask = 'acrobot'\n[keepaway]\nkeepers = 3\n", "keepaway.keepers");
}

// Issue 16: every SBB and NEAT config.toml used to carry a [sarsa] table that the run
// ignored; a user's sarsa.* key under another algorithm is now an unknown key.
TEST(TrainConfig, SarsaKeysBelongToSarsa) {
  expect_rejected("[sarsa]\nalpha = 0.5\n", "sarsa.alpha");
  expect_rejected("[train]\nalgorithm = 'neat'\n[sarsa]\nepsilon = 0.2\n", "sarsa.epsilon");
  const Config sarsa = Config::parse("[train]\nalgorithm = 'sarsa'\n[sarsa]\nalpha = 0.5\n", "t");
  ConfigReader r(sarsa);
  EXPECT_DOUBLE_EQ(read_train_config(r).learner_params<SarsaSettings>().params.alpha, 0.5);
  r.finish();
}

// A run directory written before that carries the defaults' table, which must still resume;
// a table with other values there is refused, naming the key.
TEST(TrainConfig, OldRunDirectoriesDefaultSarsaTableIsAccepted) {
  const std::string old_table =
      "[sarsa]\nalpha = 0.125\ngamma = 1.0\nlambda = 0.0\nepsilon = 0.01\ntilings = 32\n"
      "memory_bits = 20\nshared = false\nepisodes_per_generation = 100\n"
      "max_simulated_hours = 0.0\n";
  const Config c = Config::parse("[train]\nalgorithm = 'sbb'\n" + old_table, "config.toml");
  ConfigReader r(c);
  read_train_config(r, ConfigSource::run_directory);
  EXPECT_NO_THROW(r.finish());
  EXPECT_EQ(r.resolved_toml().find("sarsa"), std::string::npos) << r.resolved_toml();
  expect_rejected("[sarsa]\nalpha = 0.25\n", "sarsa.alpha is a key of train.algorithm = \"sarsa\"",
                  ConfigSource::run_directory);
  expect_rejected(old_table, "unknown", ConfigSource::user);
}

// Issue 31's two keys. The seed-000 runs already archived must keep their config text, so
// fitness.sharing_phases reaches config.toml only when it is not the default; and the
// acrobot ablation needs an empty point population.
TEST(TrainConfig, SharingInBothPhasesIsAKeyThatOldConfigsNeverShow) {
  const auto resolved = [](const std::string& text, bool* both) {
    const Config c = Config::parse(text, "t");
    ConfigReader r(c);
    *both = read_train_config(r).settings<KeepawaySettings>().fitness.sharing_both_phases;
    r.finish();
    return r.resolved_toml();
  };
  bool both = true;
  const std::string plain = resolved("[fitness]\nsharing = true\n", &both);
  EXPECT_FALSE(both);
  EXPECT_EQ(plain.find("sharing_phases"), std::string::npos) << plain;
  EXPECT_EQ(resolved("[fitness]\nsharing_phases = 'first'\n", &both), plain);
  const std::string shared = resolved("[fitness]\nsharing_phases = 'both'\n", &both);
  EXPECT_TRUE(both);
  EXPECT_NE(shared.find("sharing_phases = 'both'"), std::string::npos) << shared;
  expect_rejected("[fitness]\nsharing_phases = 'second'\n", "fitness.sharing_phases");
  expect_rejected("[fitness]\nsharing = false\nsharing_phases = 'both'\n",
                  "fitness.sharing_phases applies only with fitness.sharing = true");
  expect_rejected("[train]\nalgorithm = 'neat'\n[fitness]\nsharing_phases = 'both'\n",
                  "fitness.sharing_phases");
}

TEST(TrainConfig, AnAcrobotRunMayHaveNoPointPopulation) {
  const Config c =
      Config::parse("[train]\ntask = 'acrobot'\n[fitness]\npoints = 0\npoint_gap = 0\n", "t");
  ConfigReader r(c);
  EXPECT_EQ(read_train_config(r).settings<AcrobotSettings>().fitness.points, 0);
  r.finish();
  expect_rejected("[train]\ntask = 'acrobot'\n[fitness]\npoints = 0\n", "fitness.point_gap = 10");
  expect_rejected("[train]\ntask = 'acrobot'\n[fitness]\npoints = -1\n", "fitness.points");
}

}  // namespace
}  // namespace testbed::run
