// End-to-end tests of the `testbed` executable: what a user types and sees.
#include <sstream>

#include "app/cli_fixture.hpp"
#include "core/json_file.hpp"
#include "trajectory/acrobot.hpp"
#include "trajectory/file.hpp"
#include "trajectory/keepaway.hpp"

namespace testbed {
namespace {

TEST_F(Cli, VersionNamesTheCommit) {
  const Result r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("testbed "), std::string::npos);
  EXPECT_NE(r.out.find("commit "), std::string::npos);
}

TEST_F(Cli, EveryCommandHasHelp) {
  for (const char* cmd :
       {"--help", "acrobot --help", "acrobot run --help", "acrobot eval --help", "keepaway --help",
        "keepaway eval --help", "crossval --help", "bench --help", "train --help", "eval --help",
        "inspect --help", "tasks --help", "learners --help"}) {
    const Result r = run(cmd);
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.out.find("usage: testbed"), std::string::npos) << cmd;
  }
}

// testbed tasks lists what the registry holds: every task, its id, its keys.
TEST_F(Cli, TasksListsEveryTaskWithItsIdAndKeys) {
  const Result r = run("tasks --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json tasks = Json::parse(r.out);
  ASSERT_EQ(tasks.size(), 3u);
  EXPECT_EQ(tasks[0]["name"], "keepaway");
  EXPECT_EQ(tasks[0]["id"], "keepaway-v2");
  EXPECT_EQ(tasks[0]["options"]["keepaway.length"], 20.0);
  EXPECT_EQ(tasks[0]["options"]["keepaway.profile"], "v19");
  EXPECT_EQ(tasks[1]["name"], "acrobot");
  EXPECT_EQ(tasks[1]["id"], "acrobot-height-v1");
  EXPECT_EQ(tasks[1]["options"]["acrobot.engine"], "ode");
  EXPECT_EQ(tasks[2]["name"], "doublepole");
  EXPECT_EQ(tasks[2]["id"], "doublepole-v1");
  EXPECT_EQ(tasks[2]["options"]["doublepole.velocities"], true);
  EXPECT_NE(run("tasks").out.find("keepaway (keepaway-v2): "), std::string::npos);
  expect_bad_input(
      {{"eval x.json --task chess", "x.json"},
       {"render hand-coded --task chess --out o", "allowed: keepaway, acrobot, doublepole"}});
}

// testbed learners lists the learner registry: every learner, its id, tasks, levels and
// keys, a task's own keys under that task; and train --check resolves the same defaults.
TEST_F(Cli, LearnersListsEveryLearnerWithItsIdTasksAndKeys) {
  const Result r = run("learners --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json learners = Json::parse(r.out);
  std::vector<std::string> names;
  for (const Json& l : learners) names.push_back(l["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"sbb", "neat", "sarsa", "cmaes"}));
  EXPECT_EQ(learners[3]["options"]["cmaes.hidden"], 0);
  EXPECT_EQ(learners[0]["id"], "sbb-v1");
  EXPECT_EQ(learners[0]["levels"]["default"], 2);
  EXPECT_EQ(learners[0]["options"]["sbb.hosts"], 80);
  EXPECT_EQ(learners[1]["options"]["neat.population"], 150);
  EXPECT_EQ(learners[2]["tasks"], Json::parse(R"(["keepaway", "acrobot"])"));
  EXPECT_EQ(learners[2]["options"]["sarsa.alpha"], 0.125);
  EXPECT_FALSE(learners[2]["options"].contains("sarsa.converge_episodes"));
  EXPECT_EQ(learners[2]["task_options"]["acrobot"]["sarsa.converge_episodes"], 50);
  write("neat.toml", "[train]\nalgorithm = \"neat\"\n");
  const Result check = run("train neat.toml --check");
  ASSERT_EQ(check.code, 0) << check.err;
  EXPECT_NE(check.out.find("population = 150"), std::string::npos) << check.out;
  EXPECT_NE(run("learners").out.find("sarsa (sarsa-v1): "), std::string::npos);
  expect_bad_input({{"train neat.toml --set train.algorithm=cmaes-typo",
                     "must be one of \"sbb\", \"neat\", \"sarsa\", \"cmaes\""}});
}

TEST_F(Cli, AcrobotRunPrintsProgressAndResult) {
  const Result r = run("acrobot run");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("decision   25"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("result: goal reached after 78 decisions"), std::string::npos) << r.out;
}

TEST_F(Cli, AcrobotRunJsonHasTheDocumentedKeys) {
  const Result r = run("acrobot run --engine rk4 --case 2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  for (const char* key : {"engine", "case", "reached", "decisions", "time_s", "max_height"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["engine"], "rk4");
  EXPECT_EQ(j["case"], 2);
  EXPECT_EQ(j["decisions"], 335);
  EXPECT_DOUBLE_EQ(j["time_s"].get<double>(), 335 * 0.05);
}

TEST_F(Cli, SeedConventionStartEqualsHanging) {
  const Result a = run("acrobot run --engine rk4 --theta1-seed 4.71238898038469 --json");
  const Result b = run("acrobot run --engine rk4 --theta1 0 --json");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(Json::parse(a.out)["decisions"], Json::parse(b.out)["decisions"]);
  EXPECT_NEAR(Json::parse(a.out)["start"]["theta1"].get<double>(), 0.0, 1e-12);
}

TEST_F(Cli, ConfigFileAndSetAndFlagsCompose) {
  std::ofstream(dir_ / "exp.toml") << "[acrobot]\ncase = 2\nengine = \"rk4\"\n";
  const Result r = run("acrobot run --config exp.toml --set acrobot.lc=1.0 --case 1 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["case"], 1);  // the flag came after the file
  EXPECT_EQ(j["engine"], "rk4");
  EXPECT_EQ(j["lc"], 1.0);
  EXPECT_EQ(j["decisions"], 108);  // spec section 2: lc = 1.0 needs 21.6 s in Case 1
}

// `acrobot eval` plays a baseline through seed 001's test (evolve's acrobot_generalisation);
// the pump's counts must equal those of the cross-validation's own pump ensemble (sims'
// pump_ensemble, a second implementation), and its hanging episode `acrobot run`'s.
TEST_F(Cli, AcrobotEvalTestsABaselineAsTheCrossValidationCountsIt) {
  const Result xv = run("crossval acrobot --json");
  ASSERT_EQ(xv.code, 0) << xv.err;
  const Json checks = Json::parse(xv.out)["checks"];
  for (const int c : {1, 2}) {
    const std::string flags = " --case " + std::to_string(c) + " --json";
    const Result r = run("acrobot eval" + flags);
    ASSERT_EQ(r.code, 0) << r.err;
    const Json j = Json::parse(r.out);
    std::string detail;
    for (const Json& check : checks)
      if (check["name"] == "ensemble.case" + std::to_string(c) + ".solved_gap")
        detail = check["detail"];
    const std::string ode = detail.substr(detail.find("ode: "));
    const int solved = std::lround(j["generalisation_solved"].get<double>() * 100);
    EXPECT_EQ(ode.rfind("ode: " + std::to_string(solved) + " solved within 20 s", 0), 0u) << ode;
    EXPECT_EQ(j["hanging_decisions"], Json::parse(run("acrobot run" + flags).out)["decisions"]);
    EXPECT_EQ(j["lc"], 0.5);
  }
  // Table I's robot: the same test on lc = 1.0, its hanging episode as `acrobot run`'s.
  const Json lc1 = Json::parse(run("acrobot eval --set acrobot.lc=1.0 --json").out);
  EXPECT_EQ(lc1["lc"], 1.0);
  EXPECT_EQ(lc1["hanging_decisions"],
            Json::parse(run("acrobot run --set acrobot.lc=1.0 --json").out)["decisions"]);
  EXPECT_LT(lc1["generalisation_solved"].get<double>(), 0.5);  // spec section 2: 40-44 of 100
  // The random policy: one stream per episode from --seed, so a seed repeats exactly.
  const Result a = run("acrobot eval --policy random --seed 3 --json");
  ASSERT_EQ(a.code, 0) << a.err;
  Json ja = Json::parse(a.out),
       jb = Json::parse(run("acrobot eval --policy random --seed 3 --json").out);
  ja.erase("provenance");
  jb.erase("provenance");
  EXPECT_EQ(ja, jb);
  expect_bad_input(
      {{"acrobot eval --policy best", "unknown policy 'best' (allowed: pump, zero, random)"},
       {"acrobot eval --seed x", "--seed"}});
}

TEST_F(Cli, RecordWritesALoadableTrajectoryRelativeToTheWorkingDirectory) {
  const Result r = run("acrobot run --case 2 --record traj.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const acrobot::AcrobotTrajectory t =
      trajectory::load(dir_ / "traj.json", acrobot::acrobot_trajectory_from_json);
  EXPECT_EQ(t.decisions, 335);
  EXPECT_EQ(t.frames.size(), 336u);
  EXPECT_EQ(t.policy, "pump");
}

TEST_F(Cli, BadInputExitsTwoWithAClearMessage) {
  std::ofstream(dir_ / "unknown.toml") << "[acrobot]\ncsae = 2\n";
  std::ofstream(dir_ / "broken.toml") << "[acrobot\n";
  expect_bad_input({
      {"acrobot run --engine bullet",
       "--engine bullet: key 'acrobot.engine': must be one of \"ode\", \"rk4\""},
      {"acrobot run --case 3", "must be an integer from 1 to 2"},
      {"acrobot run --policy best", "unknown policy 'best' (allowed: pump, zero, random)"},
      {"acrobot run --theta1 nan", "--theta1: 'nan' is not finite"},
      {"acrobot run --theta1-seed inf", "--theta1-seed: 'inf' is not finite"},
      {"acrobot run --theta1 1 --theta1-seed 1", "not both"},
      {"acrobot run --config unknown.toml", "unknown.toml:2: unknown key 'acrobot.csae'"},
      {"acrobot run --config broken.toml", "broken.toml:1"},
      {"acrobot run --config missing.toml", "'missing.toml' does not exist"},
      {"acrobot run --set acrobot.lc=2", "must be a finite number from 0.01 to 1"},
      {"acrobot run --frobnicate", "unknown flag '--frobnicate'"},
      {"acrobot walk", "unknown subcommand 'walk'"},
      {"crossval pendulum", "unknown suite 'pendulum'"},
      {"bench pendulum", "unknown benchmark 'pendulum'"},
      {"fly", "unknown command 'fly'"},
  });
}

TEST_F(Cli, FailedRecordLeavesNoPartialFile) {
  const Result r = run("acrobot run --record no/such/dir/traj.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no/such/dir/traj.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "no"));
}

TEST_F(Cli, CoarseOdeStepWarns) {
  const Result r = run("acrobot run --set acrobot.ode_substeps=1 --json");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.err.find("warning: ODE step 0.05 s"), std::string::npos) << r.err;
  EXPECT_EQ(Json::parse(r.out)["decisions"], 103);  // spec section 7: ODE at 0.05 s
}

TEST_F(Cli, CrossvalJsonPassesWithAtLeastEightChecks) {
  const Result r = run("crossval acrobot --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const Json j = Json::parse(r.out);
  EXPECT_TRUE(j["pass"].get<bool>());
  ASSERT_GE(j["checks"].size(), 8u);
  bool has_discriminates = false;
  for (const Json& c : j["checks"]) {
    for (const char* key : {"name", "value", "bound", "pass"}) EXPECT_TRUE(c.contains(key)) << key;
    has_discriminates = has_discriminates || c["name"] == "discriminates";
  }
  EXPECT_TRUE(has_discriminates);
}

TEST_F(Cli, CrossvalKeepawayAgainstTheReferenceSlice) {
  // The reduced reference (tests/data/keepaway-rcss); the full one is the default.
  const std::string slice = "--reference '" TESTBED_SOURCE_DIR
                            "/tests/data/keepaway-rcss' --full-precision '" TESTBED_SOURCE_DIR
                            "/tests/data/keepaway-rcss-full-precision'";
  const Result r = run("crossval keepaway " + slice + " --episodes 40 --json");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["pass"].get<bool>(), r.code == 0);
  EXPECT_GT(j["transition_cycles"].get<long>(), 8000);
  // Full precision (noise-free, noisy, Always Hold), then rounded (noise-free, noisy).
  ASSERT_EQ(j["replays"].size(), 5u);
  EXPECT_TRUE(j["replays"][2]["full_precision"].get<bool>());
  EXPECT_FALSE(j["replays"][3]["full_precision"].get<bool>());
  for (const Json& c : j["checks"]) {
    for (const char* key : {"name", "value", "bound", "pass"}) EXPECT_TRUE(c.contains(key)) << key;
    // The physics, cycle by cycle, agrees on all five logs (the 40 episodes' statistics
    // may or may not differ at this size).
    if (c["name"].get<std::string>().rfind("replay ", 0) == 0) {
      EXPECT_TRUE(c["pass"].get<bool>()) << c["name"].get<std::string>();
    }
  }
  EXPECT_EQ(j["violations"].get<long>(), static_cast<long>(j["violation_list"].size()));
  EXPECT_FALSE(j["statistics"].empty());
  // Fails on the pre-17 dash, naming it with its cycle.
  const Result dash = run("crossval keepaway " + slice +
                          " --no-statistics --set keepaway.min_dash_power=-100 --transitions 2000");
  EXPECT_EQ(dash.code, 1);
  EXPECT_NE(dash.out.find("negative dash violations"), std::string::npos) << dash.out;
  EXPECT_NE(dash.out.find("negative dash     x"), std::string::npos) << dash.out;
  expect_bad_input({{"crossval keepaway --reference nowhere", "nowhere: no reference folder"},
                    {"crossval keepaway --full-precision nowhere",
                     "nowhere: no full-precision reference folder"},
                    {"crossval keepaway --reference " + dir_.string(), "ka.kwy"},
                    {"crossval acrobot --profile v15", "unknown flag '--profile'"},
                    {"crossval keepaway --episodes 1", "--episodes"}});
}

TEST_F(Cli, CrossvalKeepawayRestrictedVisionAgainstTheSeeSlice) {
  // The restricted-vision reference's slice (tests/data/keepaway-rcss-restricted): every
  // see message against our model must agree; the 40 episodes' statistics may or may not
  // differ at this size (the full runs are in results/rcss-restricted).
  const std::string slice =
      "crossval keepaway --vision restricted --reference '" TESTBED_SOURCE_DIR
      "/tests/data/keepaway-rcss-restricted'";
  const Result r = run(slice + " --episodes 40 --json");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["pass"].get<bool>(), r.code == 0);
  ASSERT_EQ(j["sees"].size(), 3u);
  for (const Json& s : j["sees"]) {
    EXPECT_GT(s["messages"].get<long>(), 3000) << s["run"].get<std::string>();
    EXPECT_EQ(s["violations"].get<long>(), 0) << s["run"].get<std::string>();
  }
  int see_checks = 0;
  for (const Json& c : j["checks"]) {
    if (c["name"].get<std::string>().rfind("sees ", 0) != 0) continue;
    ++see_checks;
    EXPECT_TRUE(c["pass"].get<bool>()) << c["name"].get<std::string>();
  }
  EXPECT_EQ(see_checks, 18);
  EXPECT_FALSE(j["statistics"].empty());
  // A close range of 2 m instead of the server's 3 m: the objects between are sent "close"
  // by the server and not by us; the table names the run, cycle and receiver.
  const Result near = run(slice + " --no-statistics --set keepaway.visible_distance=2");
  EXPECT_EQ(near.code, 1);
  EXPECT_NE(near.out.find("objects sent by one side only"), std::string::npos) << near.out;
  EXPECT_NE(near.out.find("sees see-hold-20: "), std::string::npos) << near.out;
  EXPECT_NE(near.out.find(", taker 1: "), std::string::npos) << near.out;
  expect_bad_input(
      {{slice + " --set keepaway.visible_angle=60", "keepaway.visible_angle must be 90"},
       {slice + " --set keepaway.view_width=wide", "view_width normal"},
       {"crossval keepaway --vision 180", "--vision: '180' is not one of 360, restricted"},
       {"crossval keepaway --vision restricted --reference " + dir_.string(), "ka.kwy"}});
}

TEST_F(Cli, KeepawayEvalWritesRcssserverLogs) {
  const Result r = run("keepaway eval --policy hand-coded --episodes 5 --rcg logs");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string kwy = file("logs/ka.kwy");
  EXPECT_NE(kwy.find("# Keepers: 3"), std::string::npos);
  int episodes = 0;
  std::istringstream lines(kwy);
  for (std::string line; std::getline(lines, line);) episodes += !line.empty() && line[0] != '#';
  EXPECT_EQ(episodes, 5) << kwy;
  EXPECT_EQ(file("logs/ka.rcg").rfind("ULG5\n", 0), 0u);
  // The logs we write read back as the reference's do: inspect checks every field.
  const Result g = run("inspect logs/ka.rcg");
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_NE(g.out.find("rcssserver game log"), std::string::npos) << g.out;
  const Result k = run("inspect logs/ka.kwy");
  EXPECT_NE(k.out.find("keepaway episode log, 3v2 on 20x20 m, 5 episodes"), std::string::npos)
      << k.out;
  write("plain", "x");
  expect_bad_input({{"keepaway eval --episodes 2 --rcg plain", "not a folder"}});
}

TEST_F(Cli, BenchRunsAndReportsRatios) {
  // Not a timing assertion: only that the command works and reports what it promises.
  const Result r = run("bench acrobot --repeats 1 --decisions 20 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["rows"].size(), 6u);
  EXPECT_EQ(j["ratios"].size(), 4u);
}

TEST_F(Cli, KeepawayEvalJsonHasTheDocumentedKeysAndIgnoresThreads) {
  const Result one = run("keepaway eval --policy random --episodes 60 --seed 5 --json");
  const Result two = run("keepaway eval --policy random --episodes 60 --seed 5 --threads 2 --json");
  ASSERT_EQ(one.code, 0) << one.err;
  ASSERT_EQ(two.code, 0) << two.err;
  const Json a = Json::parse(one.out), b = Json::parse(two.out);
  for (const char* key : {"episodes", "mean_s", "stderr_s", "std_s", "out_fraction",
                          "taken_fraction", "sim_hours", "wall_s", "x_realtime"}) {
    EXPECT_TRUE(a.contains(key)) << key;
  }
  EXPECT_EQ(a["episodes"], 60);
  EXPECT_EQ(a["mean_s"], b["mean_s"]);  // bit-identical whatever the thread count
  EXPECT_EQ(a["std_s"], b["std_s"]);
  EXPECT_DOUBLE_EQ(a["out_fraction"].get<double>() + a["taken_fraction"].get<double>(), 1.0);
}

TEST_F(Cli, KeepawayEvalSessionPlaysTheEpisodesAsOneServerRun) {
  // --session: the drop-ball count runs across resets, as in one rcssserver run, and what
  // it writes (episodes, the recorded episode, the server logs) is that session's.
  const std::string hold = "keepaway eval --policy always-hold --episodes 300 --seed 4 --json";
  const Result session =
      run(hold + " --session --episodes-out s.jsonl --record t.json --record-episode 250 --rcg s");
  const Result alone = run(hold + " --episodes-out a.jsonl");
  ASSERT_EQ(session.code, 0) << session.err;
  ASSERT_EQ(alone.code, 0) << alone.err;
  EXPECT_TRUE(Json::parse(session.out)["session"].get<bool>());
  EXPECT_FALSE(Json::parse(alone.out)["session"].get<bool>());
  std::vector<double> durations, alone_durations;
  for (const auto& [name, out] :
       {std::pair{"s.jsonl", &durations}, {"a.jsonl", &alone_durations}}) {
    std::istringstream lines(file(name));
    for (std::string line; std::getline(lines, line);)
      out->push_back(Json::parse(line)["duration_s"].get<double>());
  }
  ASSERT_EQ(durations.size(), 300u);
  EXPECT_EQ(durations.front(), alone_durations.front());  // the session's first starts afresh
  EXPECT_NE(durations, alone_durations);  // some inherited a count and dropped sooner
  const keepaway::KeepawayTrajectory t =
      trajectory::load(dir_ / "t.json", keepaway::keepaway_trajectory_from_json);
  EXPECT_EQ(t.duration_s, durations[250]);
  int logged = 0;
  std::istringstream kwy(file("s/ka.kwy"));
  for (std::string line; std::getline(kwy, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    long index = 0, start = 0, end = 0, length = 0;
    f >> index >> start >> end >> length;
    EXPECT_NEAR(0.1 * static_cast<double>(length), durations[static_cast<std::size_t>(logged)],
                1e-9)
        << line;
    ++logged;
  }
  EXPECT_EQ(logged, 300);
  expect_bad_input({{hold + " --session --threads 2", "--session plays the episodes in order"}});
}

TEST_F(Cli, KeepawayEvalWritesEpisodesAndTrajectory) {
  const Result r = run(
      "keepaway eval --policy hand-coded --episodes 7 --episodes-out eps.jsonl --record t.json");
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(dir_ / "eps.jsonl");
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    const Json j = Json::parse(line);
    EXPECT_EQ(j["episode"], lines);
    EXPECT_EQ(j["end_state"].size(), 5u);
    ++lines;
  }
  EXPECT_EQ(lines, 7);
  const keepaway::KeepawayTrajectory t =
      trajectory::load(dir_ / "t.json", keepaway::keepaway_trajectory_from_json);
  EXPECT_EQ(t.policy, "hand-coded");
  EXPECT_FALSE(t.frames.empty());
}

TEST_F(Cli, KeepawayBadInputExitsTwo) {
  expect_bad_input({
      {"keepaway eval --field 4", "must be a finite number from 5 to 100"},
      {"keepaway eval --keepers 1", "must be an integer from 2 to 11"},
      {"keepaway eval --takers 0", "must be an integer from 1 to 11"},
      {"keepaway eval --policy best",
       "unknown policy 'best' (allowed: random, always-hold, hand-coded, or a policy file "
       "FILE.json)"},
      {"keepaway eval --profile v20", "must be one of \"v19\", \"v15\", \"classic\""},
      {"keepaway eval --noise maybe", "must be one of \"on\", \"off\""},
      {"keepaway eval --set keepaway.speed=2", "unknown key 'keepaway.speed'"},
      {"keepaway eval --noise off --set keepaway.kick_noise=1", "turns every noise source off"},
      {"keepaway eval --episodes 0", "--episodes: '0' must be an integer from 1"},
      // Outputs are checked before any episode is played, and no flag takes an empty value
      // (issue 16: --episodes-out '' was ignored, nodir/ failed after 3000 episodes).
      {"keepaway eval --episodes 3000 --episodes-out nodir/x.jsonl",
       "the folder 'nodir' does not exist"},
      {"keepaway eval --episodes 3000 --record nodir/t.json", "--record nodir/t.json"},
      {"keepaway eval --episodes-out ''", "needs a value FILE, got an empty one"},
      {"train " TESTBED_SOURCE_DIR "/assets/experiments/quick.toml --out ''", "got an empty one"},
      {"train " TESTBED_SOURCE_DIR "/assets/experiments/quick.toml --seed 0x10 --out s",
       "'0x10' must be an integer"},
      {"keepaway eval --threads 0", "--threads: '0' must be an integer from 1"},
      {"keepaway eval --episodes 3 --record no/dir/t.json", "no/dir/t.json"},
      {"keepaway dance", "unknown subcommand 'dance'"},
  });
}

TEST_F(Cli, BenchKeepawayReportsTheRatio) {
  const Result r = run("bench keepaway --repeats 1 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_GT(j["cycle_over_raw_best"].get<double>(), 0.0);
  EXPECT_GT(j["x_realtime_per_core"].get<double>(), 0.0);
  // Restricted vision beside 360 degrees, in the same run.
  EXPECT_GT(j["restricted_cycle_best_ns"].get<double>(), 0.0);
  EXPECT_GT(j["restricted_over_full_median"].get<double>(), 0.0);
}

}  // namespace
}  // namespace testbed
