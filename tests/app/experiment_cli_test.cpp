// End-to-end tests of `testbed experiment` and `testbed report`: the directory layout,
// seeds and scale, resuming a batch (finished runs kept, a stopped run continued to the
// same champion), bad input, and a report with its plots and tests.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>

#include "app/cli_fixture.hpp"
#include "app/tiny_configs.hpp"
#include "core/json_file.hpp"

namespace testbed {
namespace {

// 2 phases x 3 generations of 10 hosts: well under a second a run.
const char* kTiny = R"([train]
task = "keepaway"
levels = 2
generations = 6
[sbb]
hosts = 10
gap = 5
[fitness]
games = 2
history = 6
[protocol]
report_at = [1, 6]
host_games = 4
test_games = 40
other_fields = [15]
)";

const char* kSpec = R"([experiment]
name = "tiny"
runs = 2
first_seed = 7
[tests]
test_games = 30
baselines = ["random", "always-hold"]
[[config]]
name = "shared"
file = "tiny.toml"
[[config]]
name = "plain"
file = "tiny.toml"
set = ["fitness.sharing=false"]
)";

class ExperimentCli : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    write("tiny.toml", kTiny);
    write("spec.toml", kSpec);
  }
};

TEST_F(ExperimentCli, RunsEveryConfigurationAndRunWithItsSeedAndScale) {
  const Result r = run("experiment spec.toml --out ex --scale 0.5 --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json x = read_json_file(dir_ / "ex/experiment.json");
  EXPECT_EQ(x["scale"], 0.5);
  EXPECT_EQ(x["runs_per_config"], 2);
  ASSERT_EQ(x["runs"].size(), 4u);
  for (const char* run : {"shared-run01", "shared-run02", "plain-run01", "plain-run02"}) {
    const Json s = read_json_file(dir_ / "ex/runs" / run / "summary.json");
    EXPECT_EQ(s["status"], "finished") << run;
    EXPECT_EQ(s["generations_per_level"], 3) << run;  // 6 x 0.5
    EXPECT_EQ(s["seed"], std::string(run).ends_with("01") ? 7 : 8) << run;
    EXPECT_EQ(s["final_champion"]["test"]["episodes"], 15) << run;  // the spec's 30 x 0.5
  }
  EXPECT_NE(file("ex/runs/plain-run01/config.toml").find("sharing = false"), std::string::npos);
  const Json b = read_json_file(dir_ / "ex/baselines.json");
  ASSERT_EQ(b["fields"].size(), 2u);  // the trained 20 m field and 15 m
  EXPECT_EQ(b["fields"][0]["field_m"], 20.0);
  EXPECT_EQ(b["fields"][1]["random"]["episodes"], 15);
}

TEST_F(ExperimentCli, ARerunKeepsFinishedRunsAndAStoppedRunResumesToTheSameChampion) {
  ASSERT_EQ(run("experiment spec.toml --out ex --runs 1 --quiet").code, 0);
  const std::string champion = file("ex/runs/plain-run01/champion.json");
  // Replace one run by the same run stopped after 2 generations, as an interrupt leaves it.
  write("plain.toml", file("ex/runs/plain-run01/config.toml"));
  std::filesystem::remove_all(dir_ / "ex/runs/plain-run01");
  ASSERT_EQ(run("train plain.toml --out ex/runs/plain-run01 --stop-after 2 --quiet").code, 130);
  const Result again = run("experiment spec.toml --out ex --runs 1");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("shared-run01: finished earlier"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("plain-run01: resuming"), std::string::npos) << again.out;
  EXPECT_EQ(file("ex/runs/plain-run01/champion.json"), champion);
  // The same directory with another scale would mix two experiments.
  const Result other = run("experiment spec.toml --out ex --runs 1 --scale 0.5");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("scale"), std::string::npos) << other.err;
  // So would a config file edited under finished runs.
  write("tiny.toml", std::regex_replace(kTiny, std::regex("host_games = 4"), "host_games = 5"));
  const Result edited = run("experiment spec.toml --out ex --runs 1");
  EXPECT_EQ(edited.code, 2);
  EXPECT_NE(edited.err.find("differs from the config the spec gives this run now"),
            std::string::npos)
      << edited.err;
  EXPECT_EQ(file("ex/runs/plain-run01/champion.json"), champion);
}

// --check reads the spec and every config it names, lists the runs and writes nothing.
// Three processes with --cooperate on one directory, started together: each run is
// trained by exactly one of them, the champions and baselines are one process's, and a
// plain experiment is refused while they hold the directory.
TEST_F(ExperimentCli, CooperatingProcessesShareTheRunsAndGiveOneProcesssBatch) {
  ASSERT_EQ(run("experiment spec.toml --out one --quiet").code, 0);
  const std::string co = "'" TESTBED_BINARY "' experiment spec.toml --out co --cooperate";
  const Result r = run_shell("(" + co + " > a.log 2>&1 & " + co + " > b.log 2>&1 & " + co +
                             " > c.log 2>&1 & wait) && cat a.log b.log c.log");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* run : {"shared-run01", "plain-run01", "shared-run02", "plain-run02"}) {
    EXPECT_EQ(file(std::string("one/runs/") + run + "/champion.json"),
              file(std::string("co/runs/") + run + "/champion.json"))
        << run;
    std::size_t started = 0;
    for (std::size_t at = r.out.find(std::string(run) + ": starting"); at != std::string::npos;
         at = r.out.find(std::string(run) + ": starting", at + 1))
      ++started;
    EXPECT_EQ(started, 1u) << run << "\n" << r.out;
  }
  EXPECT_EQ(file("one/baselines.json"), file("co/baselines.json"));
  // A fourth finds everything finished.
  EXPECT_EQ(run("experiment spec.toml --out co --cooperate --quiet").code, 0);
  // A plain one is refused while a cooperating one holds the directory: it starts once the
  // cooperating one has written its PID into the lock, seconds before its 4 runs end.
  const Result both =
      run_shell("(" + std::regex_replace(co, std::regex("--out co"), "--out late") +
                " --quiet & until [ -s late/lock ]; do sleep 0.01; done; '" TESTBED_BINARY
                "' experiment spec.toml --out late --quiet; echo plain=$?; wait)");
  EXPECT_NE(both.out.find("plain=2"), std::string::npos) << both.out << both.err;
  EXPECT_NE(both.err.find("is in use by process"), std::string::npos) << both.err;
}

// Issue 32, D1: two cooperating processes started together on a new directory both set it
// up; neither may take the other's half-written experiment.json for a stranger's files.
// Before the fix 9 of 39 such starts failed; 20 pairs miss that at (30/39)^20 < 1 %.
TEST_F(ExperimentCli, CooperatingProcessesStartedTogetherNeverRefuseEachOther) {
  const std::string co = "'" TESTBED_BINARY "' experiment spec.toml --out race --cooperate --quiet";
  const Result r = run_shell("for i in $(seq 20); do rm -rf race; " + co + " 2>>race.err & a=$!; " +
                             co + " 2>>race.err & b=$!; sleep 0.25; kill -9 $a $b; wait; done; "
                             "cat race.err");
  EXPECT_EQ(r.out.find("error"), std::string::npos) << r.out;
}

// Issue 32, D2: a survivor comes back to a run whose holder died. A holds a run and is
// stopped (alive, holding it); B trains the rest and, without --wait, leaves naming the run
// and its holder; with --wait it waits, and once A is killed it takes the run over and
// writes the baselines: the batch of one process.
TEST_F(ExperimentCli, ASurvivorTakesOverTheRunOfAProcessThatDied) {
  ASSERT_EQ(run("experiment spec.toml --out one --quiet").code, 0);
  const std::string co = "'" TESTBED_BINARY "' experiment spec.toml --out co --cooperate";
  // Each wait for a log line is bounded (20 s), so a failure ends the test.
  const auto until = [](const std::string& what, const std::string& log) {
    return "for i in $(seq 2000); do grep -q " + what + " " + log +
           " 2>/dev/null && break; sleep 0.01; done; ";
  };
  const Result r = run_shell("(" + co + " > a.log 2>&1 & a=$!; " + until("starting", "a.log") +
                             "kill -STOP $a; " + co + " > b.log 2>&1; echo b=$?; " + co +
                             " --wait > c.log 2>&1 & c=$!; " + until("waiting", "c.log") +
                             "kill -9 $a; wait $c; echo c=$?; echo a=$a; cat b.log c.log)");
  ASSERT_NE(r.out.find("b=0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("c=0"), std::string::npos) << r.out;
  const std::string pid = r.out.substr(r.out.find("a=") + 2, r.out.find('\n', r.out.find("a=")) -
                                                                  r.out.find("a=") - 2);
  EXPECT_NE(r.out.find("1 runs still held by other live processes: shared-run01 (process " + pid +
                       ")"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("waiting for 1 run held by other processes"), std::string::npos) << r.out;
  // C takes the run over (from A's checkpoint, or afresh when A had written none yet).
  const std::string after_wait = r.out.substr(r.out.find("waiting for 1 run"));
  EXPECT_TRUE(after_wait.find("shared-run01: resuming") != std::string::npos ||
              after_wait.find("shared-run01: starting") != std::string::npos)
      << r.out;
  for (const char* run : {"shared-run01", "plain-run01", "shared-run02", "plain-run02"})
    EXPECT_EQ(file(std::string("one/runs/") + run + "/champion.json"),
              file(std::string("co/runs/") + run + "/champion.json"))
        << run;
  EXPECT_EQ(file("one/baselines.json"), file("co/baselines.json"));
}

// The baselines are written once, and a cooperating process of another build is refused.
TEST_F(ExperimentCli, BaselinesAreWrittenOnceAndAnotherBuildMayNotCooperate) {
  ASSERT_EQ(run("experiment spec.toml --out co --cooperate --quiet").code, 0);
  write("co/baselines.json", file("co/baselines.json") + "\n");  // a mark of this write
  const std::string marked = file("co/baselines.json");
  ASSERT_EQ(run("experiment spec.toml --out co --cooperate --quiet").code, 0);
  ASSERT_EQ(run("experiment spec.toml --out co --quiet").code, 0);
  EXPECT_EQ(file("co/baselines.json"), marked);
  Json record = read_json_file(dir_ / "co/experiment.json");
  record["provenance"]["git_commit"] = "0123456789abcdef0123456789abcdef01234567";
  write("co/experiment.json", record.dump(2));
  expect_bad_input({{"experiment spec.toml --out co --cooperate",
                     "this batch is built by 0123456789abcdef0123456789abcdef01234567; this "
                     "process is "}});
  expect_bad_input({{"experiment spec.toml --out co --wait", "--wait goes with --cooperate"}});
}

// D4: a report of a batch still without baselines says so, and points at no table.
TEST_F(ExperimentCli, AReportBeforeTheBaselinesSaysTheyAreToCome) {
  ASSERT_EQ(run("experiment spec.toml --out ex --quiet").code, 0);
  std::filesystem::remove(dir_ / "ex/baselines.json");
  ASSERT_EQ(run("report ex").code, 0);
  const std::string md = file("ex/report.md");
  EXPECT_EQ(md.find("baselines are in the table above"), std::string::npos);
  EXPECT_NE(md.find("this batch has none yet"), std::string::npos) << md;
}

// D3: a run killed between its finished checkpoint and its summary is finished again by
// resuming it, to the summary it would have written (its wall times aside).
TEST_F(ExperimentCli, AFinishedRunWithoutItsSummaryIsRecovered) {
  ASSERT_EQ(run("experiment spec.toml --out ex --quiet").code, 0);
  Json summary = read_json_file(dir_ / "ex/runs/plain-run02/summary.json");
  std::filesystem::remove(dir_ / "ex/runs/plain-run02/summary.json");
  const Result again = run("experiment spec.toml --out ex");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("plain-run02: resuming"), std::string::npos) << again.out;
  Json recovered = read_json_file(dir_ / "ex/runs/plain-run02/summary.json");
  for (Json* j : {&summary, &recovered})
    for (const char* key : {"wall_s", "games_per_s", "x_realtime"}) j->erase(key);
  EXPECT_EQ(recovered, summary);
  std::filesystem::remove(dir_ / "ex/runs/shared-run01/summary.json");
  ASSERT_EQ(run("train --resume ex/runs/shared-run01 --quiet").code, 0);
  EXPECT_EQ(read_json_file(dir_ / "ex/runs/shared-run01/summary.json")["status"], "finished");
  expect_bad_input({{"train --resume ex/runs/shared-run01", "the run has already finished"}});
}

TEST_F(ExperimentCli, CheckListsTheRunsAndWritesNothing) {
  const Result r = run("experiment spec.toml --check --runs 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("shared-run01: sbb on keepaway, seed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plain-run02"), std::string::npos) << r.out;
  const Result t = run("train tiny.toml --check --set sbb.hosts=14");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("hosts = 14"), std::string::npos) << t.out;
  write("typo.toml", "[sbb]\nhostz = 3\n");
  expect_bad_input({{"train typo.toml --check", "typo.toml:2: unknown key 'sbb.hostz'"},
                    {"train --resume x --check", "give the CONFIG"}});
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 3);  // tiny, spec, typo
}

TEST_F(ExperimentCli, BadInputIsRejectedWithExitTwo) {
  write("missing.toml", std::regex_replace(kSpec, std::regex("file = \"tiny.toml\"\n\\[\\[config"),
                                           "file = \"nowhere.toml\"\n[[config"));
  write("twice.toml", std::regex_replace(kSpec, std::regex("\"plain\""), "\"shared\""));
  expect_bad_input({
      {"experiment missing.toml --out a", "nowhere.toml not found"},
      {"experiment twice.toml --out a", "duplicate configuration name 'shared'"},
      {"experiment spec.toml --out a --scale 0", "--scale: '0' must be in (0, 1]"},
      {"experiment spec.toml --out a --scale 1.5", "--scale: '1.5' must be in (0, 1]"},
      {"experiment spec.toml --out a --runs 0", "--runs: '0' must be an integer from 1"},
      {"experiment spec.toml", "--out DIR is required"},
      {"experiment absent.toml --out a", "absent.toml"},
      {"report nowhere", "an experiment directory"},
  });
  EXPECT_FALSE(std::filesystem::exists(dir_ / "a"));
}

TEST_F(ExperimentCli, TheReportHasItsTablesTestsAndPlots) {
  ASSERT_EQ(run("experiment spec.toml --out ex --quiet --threads 2").code, 0);
  const Result r = run("report ex");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = file("ex/report.md");
  for (const char* part :
       {"Scale: **1**", "| phase 2 gen 6 |", "final champion on 15.00 m", "| always-hold |",
        "Wilcoxon rank-sum", "Holm", "learning-generations.png", "champions-box.png", "fields.png",
        // 2 runs against 2 allow no 95 % interval of the shift (P(U = 0) = 1/6).
        "| shift A - B [95 %] |", " (too few runs) |"})
    EXPECT_NE(md.find(part), std::string::npos) << part;
  for (const char* png :
       {"learning-generations.png", "learning-hours.png", "champions-box.png", "fields.png"}) {
    const std::string bytes = file(std::string("ex/") + png);
    ASSERT_GT(bytes.size(), 1000u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }
}

// A claims file adds its table to the report; one naming what the batch lacks is refused
// before anything is written.
TEST_F(ExperimentCli, AClaimsFileAddsItsTableAndABadOneWritesNothing) {
  ASSERT_EQ(run("experiment spec.toml --out ex --quiet --threads 2").code, 0);
  const std::string head =
      "[claims]\ntitle = \"Tiny claims\"\n[[claim]]\ntext = \"sharing helps\"\n"
      "measure = \"final\"\nexpect = \"greater\"\n";
  write("bad.toml", head + "a = \"shared\"\nb = \"nobody\"\n");
  expect_bad_input({{"report ex --claims bad.toml",
                     "bad.toml: claim[1].b: 'nobody' is not a configuration of experiment tiny"},
                    {"report ex --claims absent.toml", "absent.toml"}});
  EXPECT_FALSE(std::filesystem::exists(dir_ / "ex/report.md"));
  write("claims.toml", head +
                           "a = \"shared\"\nb = \"plain\"\n[[claim]]\ntext = \"beats random\"\n"
                           "measure = \"field:15\"\na = \"plain\"\nbaseline = \"random\"\n"
                           "expect = \"greater\"\n");
  const Result r = run("report ex --claims claims.toml");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = file("ex/report.md");
  for (const char* part : {"## Tiny claims", "| – | sharing helps | – |", "| – | beats random | – |",
                           "rank-sum: W ", "sign test: ", "(scale 1)", "## Statistical tests"})
    EXPECT_NE(md.find(part), std::string::npos) << part << "\n" << md;
  EXPECT_LT(md.find("## Tiny claims"), md.find("## Statistical tests"));
  // The same table for machines: written beside the report, and printed with --json.
  const Result j = run("report ex --claims claims.toml --json");
  ASSERT_EQ(j.code, 0) << j.err;
  const Json printed = Json::parse(j.out);
  EXPECT_EQ(printed, read_json_file(dir_ / "ex/claims.json"));
  ASSERT_EQ(printed["rows"].size(), 2u);
  EXPECT_EQ(printed["rows"][0]["text"], "sharing helps");
  EXPECT_EQ(printed["rows"][1]["parts"][0]["compared"], "plain vs random");
  expect_bad_input({{"report ex --json", "--json goes with --claims FILE"}});
}

TEST_F(ExperimentCli, AnAcrobotReportHasTheDistributionsAndTheComparisonsWithinACase) {
  write("acrobot.toml", kTinyAcrobot);
  write("acrobot-spec.toml",
        "[experiment]\nname = \"tiny-acrobot\"\nruns = 2\n"
        "[[config]]\nname = \"sbb-case1\"\nfile = \"acrobot.toml\"\n"
        "[[config]]\nname = \"small-case1\"\nfile = \"acrobot.toml\"\nset = [\"sbb.hosts=8\", "
        "\"sbb.gap=4\"]\n"
        "[[config]]\nname = \"sbb-case2\"\nfile = \"acrobot.toml\"\nset = [\"acrobot.case=2\"]\n");
  ASSERT_EQ(run("experiment acrobot-spec.toml --out ac --quiet --threads 2").code, 0);
  const Result r = run("report ac");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = file("ac/report.md");
  for (const char* part :
       {"generalisation starts solved (%)", "time to goal", "LSTD", "acrobot-generalisation.png"})
    EXPECT_NE(md.find(part), std::string::npos) << part;
  // Case 1 configurations are compared with each other, never with Case 2.
  EXPECT_NE(md.find("| sbb-case1 | small-case1 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| sbb-case1 | sbb-case2 |"), std::string::npos) << md;
  EXPECT_EQ(file("ac/acrobot-generalisation.png").substr(1, 3), "PNG");
  // The champions' sizes reach the claims (issue 31): an SBB champion's symbionts of both
  // levels hold at least one instruction each.
  write("sizes.toml",
        "[[claim]]\ntext = \"sizes\"\na = \"sbb-case2\"\nexpect = \"describe\"\n"
        "[[claim.part]]\nmeasure = \"size:instructions\"\n"
        "[[claim.part]]\nmeasure = \"size:symbionts\"\n");
  const Result c = run("report ac --claims sizes.toml --json");
  ASSERT_EQ(c.code, 0) << c.err;
  const Json parts = Json::parse(c.out)["rows"][0]["parts"];
  ASSERT_EQ(parts.size(), 2u);
  const double instructions = parts[0]["five_numbers"][0], symbionts = parts[1]["five_numbers"][0];
  EXPECT_GE(symbionts, 2.0);  // a host holds two symbionts at least
  EXPECT_GE(instructions, symbionts);
}

// A double-pole experiment reports its own champions: runs solved, evaluations to solve
// (as each run's summary.json has them) and generalisation starts, never the acrobot's.
TEST_F(ExperimentCli, ADoublePoleReportHasTheEvaluationsToSolve) {
  write("dp.toml", kTinyDoublePole);  // each run's seed is the experiment's
  write("dp-spec.toml",
        "[experiment]\nname = \"tiny-doublepole\"\nruns = 2\n"
        "[[config]]\nname = \"bang\"\nfile = \"dp.toml\"\n"
        "[[config]]\nname = \"level\"\nfile = \"dp.toml\"\n"
        "set = [\"neat.outputs=\\\"level\\\"\", \"doublepole.force_levels=101\"]\n");
  ASSERT_EQ(run("experiment dp-spec.toml --out dp --quiet --threads 2").code, 0);
  const Result r = run("report dp");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = file("dp/report.md");
  for (const char* part : {"| bang | 2 | 2 |", "| level | 2 | 2 |", "evaluations to solve",
                           "generalisation starts balanced (of 625)", "33 184", "| bang | level |"})
    EXPECT_NE(md.find(part), std::string::npos) << part << "\n" << md;
  for (const char* part : {"from hanging", "acrobot-generalisation.png"})
    EXPECT_EQ(md.find(part), std::string::npos) << part;
  double sum = 0;
  for (const char* run : {"bang-run01", "bang-run02"})
    sum += read_json_file(dir_ / "dp/runs" / run / "summary.json")["evaluations_to_solve"]
               .get<double>();
  char mean[32];
  std::snprintf(mean, sizeof mean, "; %.2f ± ", sum / 2);
  EXPECT_NE(md.find(mean), std::string::npos) << mean << "\n" << md;
}

}  // namespace
}  // namespace testbed
