// Issue 16: a run can be stopped at any instant, SIGKILL included, and continued to the
// run it would have been. A tiny two-level run is killed at 20 instants drawn from a fixed
// seed (before its first checkpoint and in the first generation of level 2 among them),
// continued after each, and compared with an uninterrupted run.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <thread>
#include <vector>

#include "app/cli_fixture.hpp"
#include "app/tiny_configs.hpp"
#include "core/json_file.hpp"

extern char** environ;

namespace testbed {
namespace {

using KillResume = Cli;
using Clock = std::chrono::steady_clock;

// An instant of a run: `delay` after `lines` generations are logged; with 0 lines, after
// the run directory appears; with -1, after the process starts.
struct Instant {
  int lines;
  std::chrono::milliseconds delay;
};

std::size_t logged_lines(const fs::path& log) {
  const std::string text = slurp(log);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST_F(KillResume, TwentySigkillsAtAnyInstantLeaveTheRunItWouldHaveBeen) {
  write("tiny.toml", kTinyKeepaway);
  ASSERT_EQ(run("train tiny.toml --out whole --quiet").code, 0);
  const std::size_t generations = logged_lines(dir_ / "whole/generations.jsonl");  // 2 x 4

  std::mt19937_64 rng(16);
  std::vector<Instant> instants;
  for (int i = 0; i < 17; ++i)
    instants.push_back(
        {static_cast<int>(rng() % (generations - 1)), std::chrono::milliseconds(rng() % 40)});
  // Before the run directory exists, and before its first checkpoint is written.
  instants.push_back({-1, std::chrono::milliseconds(0)});
  instants.push_back({0, std::chrono::milliseconds(0)});
  // In the first generation of level 2 (a generation takes tens of milliseconds).
  instants.push_back({static_cast<int>(generations / 2), std::chrono::milliseconds(5)});
  std::stable_sort(instants.begin(), instants.end(),
                   [](const Instant& a, const Instant& b) { return a.lines < b.lines; });

  const fs::path out = dir_ / "killed";
  const std::string config = (dir_ / "tiny.toml").string(), binary = TESTBED_BINARY;
  int killed = 0;
  for (const Instant& at : instants) {
    // A run killed before its directory was renamed into place has none: start it again.
    std::vector<std::string> args{binary, "train"};
    if (fs::exists(out))
      args.insert(args.end(), {"--resume", out.string(), "--quiet"});
    else
      args.insert(args.end(), {config, "--out", out.string(), "--quiet"});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t quiet;
    posix_spawn_file_actions_init(&quiet);
    posix_spawn_file_actions_addopen(&quiet, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&quiet, 2, (dir_ / "stderr.txt").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, argv[0], &quiet, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&quiet);
    const auto give_up = Clock::now() + std::chrono::seconds(30);
    int status = 0;
    bool exited = false;
    const auto reached = [&] {
      return at.lines < 0 || (at.lines == 0 && fs::exists(out / "config.toml")) ||
             (at.lines > 0 &&
              logged_lines(out / "generations.jsonl") >= static_cast<std::size_t>(at.lines));
    };
    while (!reached() && Clock::now() < give_up) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    if (!exited) {
      std::this_thread::sleep_for(at.delay);
      kill(pid, SIGKILL);
      ASSERT_EQ(waitpid(pid, &status, 0), pid);
    }
    if (WIFSIGNALED(status)) {
      ++killed;
      continue;
    }
    // It ended on its own before the instant came: that must be the whole run.
    ASSERT_EQ(WEXITSTATUS(status), 0) << file("stderr.txt");
    break;
  }
  EXPECT_GE(killed, 18) << "most instants fall before the run's end";
  if (!fs::exists(out / "summary.json") ||
      read_json_file(out / "summary.json")["status"] != "finished") {
    const Result last = run("train --resume killed --quiet");
    ASSERT_EQ(last.code, 0) << last.err;
  }
  EXPECT_EQ(file("whole/champion.json"), file("killed/champion.json"));
  for (const auto& e : fs::directory_iterator(dir_ / "whole/champions")) {
    const std::string name = "champions/" + e.path().filename().string();
    EXPECT_EQ(file("whole/" + name), file("killed/" + name)) << name;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "whole/champions"), {}),
            std::distance(fs::directory_iterator(dir_ / "killed/champions"), {}));
  EXPECT_EQ(log_without_wall("whole"), log_without_wall("killed"));
  // Nothing of the killed writers is left: no temporary files, no temporary twin.
  for (const auto& e : fs::recursive_directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace testbed
