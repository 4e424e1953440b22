// Experiment specs: the shipped seed protocols plan the runs they describe, --scale and
// --runs change exactly what they promise, and bad specs are rejected by name.
#include "evolve/experiment/experiment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "evolve/arenas/acrobot_settings.hpp"
#include "evolve/arenas/keepaway_settings.hpp"
#include "evolve/sbb/params.hpp"
#include "evolve/training/train_config.hpp"
#include "sims/doublepole/params.hpp"

namespace testbed::run {
namespace {

namespace fs = std::filesystem;

const fs::path kExperiments = fs::path(TESTBED_SOURCE_DIR) / "assets" / "experiments";

ExperimentSpec shipped(const std::string& name) {
  const fs::path file = kExperiments / name;
  return parse_experiment_spec(read_file(file), file.string(), kExperiments);
}

TrainConfig read(const PlannedRun& p) {
  const Config c = Config::parse(p.config_toml, p.name);
  ConfigReader r(c);
  TrainConfig t = read_train_config(r);
  r.finish();
  return t;
}

// The lines of `a` that `b` lacks.
std::vector<std::string> lines_not_in(const std::string& a, const std::string& b) {
  const auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  };
  const std::vector<std::string> of_b = lines(b);
  std::vector<std::string> out;
  for (const std::string& line : lines(a))
    if (std::find(of_b.begin(), of_b.end(), line) == of_b.end()) out.push_back(line);
  return out;
}

// The lc sensitivity batch is seed 001's Case 2 SBB and NEAT, seed for seed, with only the
// robot changed to Table I's lc = 1.0.

TEST(ExperimentSpec, Seed000PlansTwelveRunsOfEachVariantOnSharedSeeds) {
  const ExperimentSpec spec = shipped("seed000-keepaway.toml");
  const std::vector<PlannedRun> plan = plan_runs(spec, {});
  ASSERT_EQ(plan.size(), 36u);
  EXPECT_EQ(plan[0].name, "sbb-diversity-run01");
  EXPECT_EQ(plan[1].name, "sbb-no-diversity-run01");
  EXPECT_EQ(plan[2].name, "sbb-sharing-both-run01");
  EXPECT_EQ(plan[35].name, "sbb-sharing-both-run12");
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const TrainConfig t = read(plan[i]);
    EXPECT_EQ(t.seed, 1 + i / 3);
    EXPECT_EQ(t.generations, 250);
    EXPECT_EQ(t.settings<KeepawaySettings>().protocol.report_at,
              (std::vector<double>{1, 125, 250}));
    EXPECT_EQ(t.settings<KeepawaySettings>().protocol.test_games, 1000);
    EXPECT_EQ(t.settings<KeepawaySettings>().protocol.other_fields,
              (std::vector<double>{15, 25, 30}));
    EXPECT_EQ(t.settings<KeepawaySettings>().fitness.sharing, i % 3 != 1);
    EXPECT_EQ(t.settings<KeepawaySettings>().fitness.sharing_both_phases, i % 3 == 2);
    // Seed 000 ran on rcssserver 15.1: the pre-17 dash of the v15 profile.
    EXPECT_EQ(t.settings<KeepawaySettings>().params.profile, keepaway::Profile::v15);
  }
  // Sharing in both phases differs from sbb-diversity in that key alone.
  EXPECT_EQ(lines_not_in(plan[2].config_toml, plan[0].config_toml),
            (std::vector<std::string>{"sharing_phases = 'both'"}));
  EXPECT_EQ(spec.tests.baselines.size(), 3u);
}

TEST(ExperimentSpec, ScaleShrinksGenerationsReportsAndTestGamesOnly) {
  const ExperimentSpec spec = shipped("seed000-keepaway.toml");
  const std::vector<PlannedRun> plan = plan_runs(spec, {0.1, 2});
  ASSERT_EQ(plan.size(), 6u);
  const TrainConfig t = read(plan[0]);
  EXPECT_EQ(t.generations, 25);
  EXPECT_EQ(t.settings<KeepawaySettings>().protocol.report_at,
            (std::vector<double>{1, 13, 25}));  // ceil(12.5) = 13
  EXPECT_EQ(t.settings<KeepawaySettings>().protocol.host_games, 10);
  EXPECT_EQ(t.settings<KeepawaySettings>().protocol.test_games, 100);
  EXPECT_EQ(t.learner_params<sbb::Params>().hosts, 80);                                   // population stays
  EXPECT_EQ(t.settings<KeepawaySettings>().fitness.games, 10);  // P stays
  EXPECT_EQ(t.levels, 2);
  EXPECT_EQ(read(plan[3]).seed, 2u);
  // A tiny scale still leaves at least one of everything.
  const TrainConfig tiny = read(plan_runs(spec, {1e-6, 1})[0]);
  EXPECT_EQ(tiny.generations, 1);
  EXPECT_EQ(tiny.settings<KeepawaySettings>().protocol.report_at, (std::vector<double>{1}));
  EXPECT_EQ(tiny.settings<KeepawaySettings>().protocol.test_games, 1);
}

TEST(ExperimentSpec, Seed001PlansEveryAlgorithmAndCase) {
  const ExperimentSpec spec = shipped("seed001-acrobot.toml");
  EXPECT_EQ(spec.runs, 100);
  const std::vector<PlannedRun> plan = plan_runs(spec, {0.1, 1});
  ASSERT_EQ(plan.size(), 6u);
  const char* algorithms[] = {"sbb", "sbb", "neat", "neat", "sarsa", "sarsa"};
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const TrainConfig t = read(plan[i]);
    EXPECT_EQ(plan[i].task, "acrobot");
    EXPECT_EQ(plan[i].algorithm, algorithms[i]);
    EXPECT_EQ(t.settings<AcrobotSettings>().params.case_id, i % 2 == 0 ? 1 : 2) << plan[i].name;
  }
  EXPECT_EQ(read(plan[0]).generations, 5);   // 50 per level
  EXPECT_EQ(read(plan[2]).generations, 10);  // NEAT's 94 rounds up
}

// Issue 31: seed 001 at full scale on RK4, with the ablation of the point population, and
// Case 2 on ODE; each configuration is the shipped config with only the keys named changed.
TEST(ExperimentSpec, Seed001FullScaleBatchesChangeOnlyTheEngineAndThePoints) {
  const ExperimentSpec rk4 = shipped("seed001-acrobot-rk4.toml");
  EXPECT_EQ(rk4.runs, 20);
  const std::vector<PlannedRun> plan = plan_runs(rk4, {1, 1});
  ASSERT_EQ(plan.size(), 8u);
  const std::vector<PlannedRun> ode = plan_runs(shipped("seed001-acrobot.toml"), {1, 1});
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(plan[i].name, ode[i].name);
    EXPECT_EQ(lines_not_in(plan[i].config_toml, ode[i].config_toml),
              (std::vector<std::string>{"engine = 'rk4'"}))
        << plan[i].name;
  }
  for (std::size_t i : {6u, 7u}) {
    const TrainConfig t = read(plan[i]);
    EXPECT_EQ(t.settings<AcrobotSettings>().fitness.points, 0) << plan[i].name;
    EXPECT_EQ(t.settings<AcrobotSettings>().params.case_id, 2);
    EXPECT_EQ(t.generations, read(plan[i - 5]).generations);  // sbb/neat-case2: same tmax
    EXPECT_EQ(t.decision_budget, read(plan[i - 5]).decision_budget);
  }
  EXPECT_EQ(plan[6].algorithm, "sbb");
  EXPECT_EQ(plan[7].algorithm, "neat");
  const ExperimentSpec case2 = shipped("seed001-ode-case2.toml");
  EXPECT_EQ(case2.runs, 10);
  const std::vector<PlannedRun> c2 = plan_runs(case2, {1, 1});
  ASSERT_EQ(c2.size(), 2u);
  EXPECT_EQ(c2[0].config_toml, ode[1].config_toml);  // sbb-case2, as seed001-scale1 ran it
  EXPECT_EQ(c2[1].config_toml, ode[3].config_toml);  // neat-case2
}

TEST(ExperimentSpec, LcSensitivityIsSeed001sCase2WithOnlyTheRobotChanged) {
  const std::vector<PlannedRun> lc1 = plan_runs(shipped("seed001-lc-sensitivity.toml"), {0.1, 2});
  const std::vector<PlannedRun> seed001 = plan_runs(shipped("seed001-acrobot.toml"), {0.1, 2});
  ASSERT_EQ(lc1.size(), 4u);
  for (const PlannedRun& p : lc1) {
    const std::string base = p.config.substr(0, p.config.size() - std::string("-lc1").size());
    const auto same = std::find_if(seed001.begin(), seed001.end(), [&](const PlannedRun& q) {
      return q.config == base && q.index == p.index;
    });
    ASSERT_NE(same, seed001.end()) << p.name;
    const TrainConfig a = read(p), b = read(*same);
    EXPECT_EQ(p.algorithm, same->algorithm);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.generations, b.generations);
    EXPECT_EQ(a.settings<AcrobotSettings>().params.case_id, 2);
    EXPECT_EQ(a.settings<AcrobotSettings>().params.model.lc1, 1.0);
    EXPECT_EQ(a.settings<AcrobotSettings>().params.model.lc2, 1.0);
    EXPECT_EQ(b.settings<AcrobotSettings>().params.model.lc1, 0.5);
    // Everything else is equal: the resolved configs differ in the one line of acrobot.lc.
    EXPECT_EQ(lines_not_in(p.config_toml, same->config_toml),
              (std::vector<std::string>{"lc = 1.0"}))
        << p.name;
    EXPECT_EQ(lines_not_in(same->config_toml, p.config_toml),
              (std::vector<std::string>{"lc = 0.5"}))
        << p.name;
  }
}

TEST(ExperimentSpec, ScaledCountRoundsUpToAtLeastOne) {
  EXPECT_EQ(scaled_count(250, 0.1), 25);
  EXPECT_EQ(scaled_count(125, 0.1), 13);
  EXPECT_EQ(scaled_count(1000, 0.2), 200);
  EXPECT_EQ(scaled_count(3, 0.01), 1);
  EXPECT_EQ(scaled_count(94, 1.0), 94);
}

void expect_rejected(const std::string& text, const std::string& expect) {
  try {
    parse_experiment_spec(text, "spec.toml", kExperiments);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("spec.toml"), std::string::npos) << e.what();
  }
}

TEST(ExperimentSpec, BadSpecsNameTheKeyAndWhatIsAllowed) {
  const std::string head = "[experiment]\nname = \"x\"\n";
  const std::string ok = "[[config]]\nname = \"a\"\nfile = \"quick.toml\"\n";
  expect_rejected(head + "[[config]]\nname = \"a\"\nfile = \"missing.toml\"\n",
                  "missing.toml not found");
  expect_rejected(head + ok + ok, "duplicate configuration name 'a'");
  expect_rejected(head + "[[config]]\nname = \"a/b\"\nfile = \"quick.toml\"\n", "config[1].name");
  expect_rejected(head + "runs = 0\n" + ok, "experiment.runs: must be an integer from 1");
  expect_rejected(head + "colour = 1\n" + ok, "experiment.colour: unknown key");
  expect_rejected(head, "give at least one [[config]]");
  expect_rejected(ok, "missing table [experiment]");
  expect_rejected(head + "[tests]\nbaselines = [\"pump\"]\n" + ok,
                  "'pump' is not a baseline an experiment runs (keepaway: random, always-hold, "
                  "hand-coded)");
  expect_rejected(head + "[[config]]\nname = \"a\"\nfile = \"quick.toml\"\nset = [\"x\"]\n",
                  "'x' must be key=value");
}

}  // namespace
}  // namespace testbed::run
