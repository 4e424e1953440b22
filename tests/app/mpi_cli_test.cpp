// `testbed train` and `testbed experiment` under mpiexec: results byte-identical to one
// process, and a rank that stops answering stops the job within its timeout with the
// checkpoint kept (and so does a rank that dies), from which --resume reaches the
// uninterrupted result. Skipped (with a message) in builds without MPI.
#include <gtest/gtest.h>

#include <regex>

#include "app/cli_fixture.hpp"
#include "app/tiny_configs.hpp"
#include "core/json_file.hpp"

namespace testbed {
namespace {

#ifndef TESTBED_LEAK_ENV
#define TESTBED_LEAK_ENV ""
#endif
// The environment of every launch. OpenMPI refuses root and more ranks than cores
// without the first three; MPICH ignores them. In sanitizer builds CMake adds
// ASAN_OPTIONS=detect_leaks=0: MPICH leaks a few allocations from modules LSan cannot
// name (so no suppression matches); the same code runs leak-checked in the other tests.
#define TESTBED_LAUNCHER_ENV                                   \
  "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " \
  "OMPI_MCA_rmaps_base_oversubscribe=1 " TESTBED_LEAK_ENV

class MpiCli : public Cli {
 protected:
  void SetUp() override {
#ifndef TESTBED_MPIEXEC
    GTEST_SKIP() << "built without MPI (scripts/setup installs MPICH)";
#endif
    Cli::SetUp();
    write("tiny.toml", kTinyKeepaway);
  }
  Result mpirun(int ranks, const std::string& args) {
#ifdef TESTBED_MPIEXEC
    return run_shell(TESTBED_LAUNCHER_ENV "'" TESTBED_MPIEXEC "' -n " + std::to_string(ranks) +
                     " '" TESTBED_BINARY "' " + args);
#else
    (void)ranks;
    return run(args);
#endif
  }
};

TEST_F(MpiCli, ThreeRanksTrainTheSameChampionAsOneProcess) {
  ASSERT_EQ(run("train tiny.toml --out single --threads 2 --quiet").code, 0);
  const Result r = mpirun(3, "train tiny.toml --out ranks");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("on each of 3 MPI ranks"), std::string::npos) << r.out;
  EXPECT_EQ(file("single/champion.json"), file("ranks/champion.json"));
  EXPECT_EQ(read_json_file(dir_ / "ranks/summary.json")["mpi_ranks"], 3);
  // One rank under the launcher is the plain single process.
  ASSERT_EQ(mpirun(1, "train tiny.toml --out one --quiet").code, 0);
  EXPECT_EQ(file("single/champion.json"), file("one/champion.json"));
  EXPECT_EQ(read_json_file(dir_ / "one/summary.json")["mpi_ranks"], 1);
}

TEST_F(MpiCli, AnExperimentUnderTwoRanksEqualsOneProcess) {
  write("spec.toml",
        "[experiment]\nname = \"m\"\nruns = 2\n"
        "[[config]]\nname = \"a\"\nfile = \"tiny.toml\"\n");
  ASSERT_EQ(run("experiment spec.toml --out one --quiet").code, 0);
  const Result r = mpirun(2, "experiment spec.toml --out two --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* run : {"a-run01", "a-run02"})
    EXPECT_EQ(file(std::string("one/runs/") + run + "/champion.json"),
              file(std::string("two/runs/") + run + "/champion.json"))
        << run;
}

// The cluster script (scripts/experiment.sbatch) run outside Slurm with 3 ranks: the same
// runs, champions and baselines as one process.
TEST_F(MpiCli, TheSlurmScriptOnThreeRanksGivesTheBatchOfOneProcess) {
#ifdef TESTBED_MPIEXEC
  write("spec.toml",
        "[experiment]\nname = \"m\"\nruns = 2\n[tests]\ntest_games = 12\n"
        "baselines = [\"random\"]\n[[config]]\nname = \"a\"\nfile = \"tiny.toml\"\n");
  ASSERT_EQ(run("experiment spec.toml --out one --quiet --scale 0.5").code, 0);
  const Result r =
      run_shell(TESTBED_LAUNCHER_ENV
                "SPEC=spec.toml OUT=three RANKS=3 THREADS=1 "
                "SCALE=0.5 QUIET=1 TESTBED='" TESTBED_BINARY "' MPIRUN='" TESTBED_MPIEXEC
                "' bash '" TESTBED_SOURCE_DIR "/scripts/experiment.sbatch'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("on 3 rank(s) x 1 thread(s)"), std::string::npos) << r.out;
  for (const char* run : {"a-run01", "a-run02"}) {
    EXPECT_EQ(file(std::string("one/runs/") + run + "/champion.json"),
              file(std::string("three/runs/") + run + "/champion.json"))
        << run;
    EXPECT_EQ(read_json_file(dir_ / "three/runs" / run / "summary.json")["mpi_ranks"], 3);
  }
  EXPECT_EQ(file("one/baselines.json"), file("three/baselines.json"));
  // A bad spec stops before any rank starts.
  const Result bad =
      run_shell("SPEC=absent.toml OUT=x TESTBED='" TESTBED_BINARY "' MPIRUN='" TESTBED_MPIEXEC
                "' bash '" TESTBED_SOURCE_DIR "/scripts/experiment.sbatch'");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("absent.toml"), std::string::npos) << bad.err;
#endif
}

TEST_F(MpiCli, OnlyTrainAndExperimentRunOnSeveralRanks) {
  const Result r = mpirun(2, "keepaway eval --policy random --episodes 2");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("only train and experiment run under MPI"), std::string::npos) << r.err;
}

// What became of a job whose rank 2 was struck by a signal.
struct Struck {
  int code = -1;
  double seconds = 0;
  bool found = false;
};

class MpiFailure : public MpiCli {
 protected:
  void SetUp() override {
    MpiCli::SetUp();
    if (IsSkipped()) return;
    write("long.toml",
          std::regex_replace(kTinyKeepaway, std::regex("generations = 4"), "generations = 40"));
    ASSERT_EQ(run("train long.toml --out whole --threads 2 --quiet").code, 0);
  }
  // Runs a 40-generation job on 3 ranks into `out` and sends rank 2 `signal` once three
  // generations are logged in `log` (the launcher's environment tells the ranks apart).
  // The job trains `out` from long.toml, or runs `command` (an experiment) when given.
  Struck strike(const std::string& out, const std::string& signal,
                const std::string& command = "", const std::string& log = "") {
    std::ofstream(dir_ / "strike.sh")
        << TESTBED_LAUNCHER_ENV "'"
#ifdef TESTBED_MPIEXEC
        TESTBED_MPIEXEC
#endif
                                "' -n 3 '" TESTBED_BINARY "' "
        << (command.empty() ? "train long.toml" : command) << " --out " << out
        << " --quiet --rank-timeout 2 >job.out 2>job.err & job=$!\n"
           "n=0; while [ \"$(wc -l < "
        << (log.empty() ? out + "/generations.jsonl" : log)
        << " 2>/dev/null || echo 0)\" -lt 3 ] && [ $n -lt 3000 ]; do sleep "
           "0.01; n=$((n+1)); done\n"
           "rank2() { tr '\\0' '\\n' < /proc/$1/environ 2>/dev/null | "
           "grep -Eq '^(PMI_RANK|OMPI_COMM_WORLD_RANK)=2$'; }\n"
           "for p in $(pgrep -f 'out "
        << out
        << "'); do\n"
           // The worker: rank 2's process whose parent (its supervisor) is rank 2's too.
           "  if rank2 $p && rank2 $(awk '/^PPid:/{print $2}' /proc/$p/status); then kill -"
        << signal
        << " $p; echo $p > struck.pid; fi\n"
           "done\n"
           "wait $job; echo $? > rc\n"
           "kill -CONT $(cat struck.pid) 2>/dev/null; kill -KILL $(cat struck.pid) 2>/dev/null; "
           "exit 0\n";
    const auto start = std::chrono::steady_clock::now();
    Struck s;
    if (run_shell("sh strike.sh").code != 0) return s;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    s.found = std::filesystem::exists(dir_ / "struck.pid");
    s.code = std::stoi(file("rc"));
    return s;
  }
  // The job's error names rank 2, its PID and the signal that killed it.
  void expect_rank_2_named_killed() {
    EXPECT_NE(file("job.err").find("MPI rank 2 of 3 (PID " +
                                   file("struck.pid").substr(0, file("struck.pid").size() - 1) +
                                   ") was killed by signal 9"),
              std::string::npos)
        << file("job.err");
  }
  // The checkpoint of the last finished generation is there, and resuming it (one
  // process) reaches the champion of the uninterrupted run.
  void expect_resumable(const std::string& out) {
    const Json checkpoint = read_json_file(dir_ / out / "checkpoint.json");
    EXPECT_FALSE(checkpoint["finished"].get<bool>());
    ASSERT_EQ(run("train --resume " + out + " --quiet").code, 0);
    EXPECT_EQ(file("whole/champion.json"), file(out + "/champion.json"));
  }
};

TEST_F(MpiFailure, ASilentRankStopsTheJobWithinItsTimeoutAndTheRunResumes) {
  const Struck s = strike("frozen", "STOP");
  ASSERT_TRUE(s.found) << "rank 2 was not found";
  EXPECT_NE(s.code, 0);
  EXPECT_NE(file("job.err").find("no answer from rank 2"), std::string::npos) << file("job.err");
  EXPECT_LT(s.seconds, 60.0);  // not a hang: the job ends soon after the 2 s timeout
  expect_resumable("frozen");
}

TEST_F(MpiFailure, ADeadRankStopsTheJobAndTheRunResumes) {
  const Struck s = strike("killed", "KILL");
  ASSERT_TRUE(s.found) << "rank 2 was not found";
  EXPECT_NE(s.code, 0);
  // Named by its supervisor (issue 16: only the launcher's message, with another rank's PID).
  expect_rank_2_named_killed();
  EXPECT_NE(file("job.err").find("continue it with: testbed train --resume killed"),
            std::string::npos);
  EXPECT_LT(s.seconds, 60.0);
  expect_resumable("killed");
}

// Issue 32: a rank killed mid-batch under `mpiexec testbed experiment` ends the job naming
// the rank, and running the experiment again resumes to the batch of one process.
TEST_F(MpiFailure, ADeadRankStopsAnExperimentAndRerunningItGivesTheSameBatch) {
  write("long-spec.toml",
        "[experiment]\nname = \"long\"\nruns = 2\n[[config]]\nname = \"c\"\n"
        "file = \"long.toml\"\n");
  ASSERT_EQ(run("experiment long-spec.toml --out one --threads 2 --quiet").code, 0);
  // Struck during its second run, after the first has finished.
  const Struck s = strike("batch", "KILL", "experiment long-spec.toml",
                          "batch/runs/c-run02/generations.jsonl");
  ASSERT_TRUE(s.found) << "rank 2 was not found";
  EXPECT_NE(s.code, 0);
  expect_rank_2_named_killed();
  EXPECT_NE(file("job.err").find("run the same testbed experiment command again"),
            std::string::npos)
      << file("job.err");
  EXPECT_LT(s.seconds, 60.0);
  const Result again = run("experiment long-spec.toml --out batch --quiet");
  ASSERT_EQ(again.code, 0) << again.err;
  for (const char* r : {"c-run01", "c-run02"})
    EXPECT_EQ(file(std::string("one/runs/") + r + "/champion.json"),
              file(std::string("batch/runs/") + r + "/champion.json"))
        << r;
}

}  // namespace
}  // namespace testbed
