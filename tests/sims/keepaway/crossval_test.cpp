// The keepaway cross-validation against rcssserver 19, reduced to the slice of the
// reference committed in tests/data/keepaway-rcss (its README says where it comes from);
// the full check is `testbed crossval keepaway` on shared/reference/keepaway-rcss/data.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include "core/error.hpp"
#include "core/json_file.hpp"
#include "evolve/arenas/keepaway_baseline_policy.hpp"
#include "evolve/play/rollout.hpp"
#include "sims/keepaway/episode.hpp"
#include "sims/keepaway/episode_stats.hpp"
#include "sims/keepaway/rcss_log.hpp"
#include "sims/keepaway/rcss_writer.hpp"
#include "sims/keepaway/transition_replay.hpp"

namespace testbed::keepaway {
namespace {

namespace fs = std::filesystem;

const fs::path kSlice = fs::path(TESTBED_SOURCE_DIR) / "tests/data/keepaway-rcss";

const fs::path kFullPrecisionSlice =
    fs::path(TESTBED_SOURCE_DIR) / "tests/data/keepaway-rcss-full-precision";

const rcss::ReferenceRun& noise_free_run() {
  static const rcss::ReferenceRun run =
      rcss::read_reference_run(kSlice / "sayfix-nonoise-hand-20", true);
  return run;
}

const rcss::ReferenceRun& full_precision_run() {
  static const rcss::ReferenceRun run =
      rcss::read_reference_run(kFullPrecisionSlice / "fullprec-nonoise-hand-20", true);
  return run;
}

long violations(const ReplayResult& r, const std::string& category) {
  const auto it = r.categories.find(category);
  return it == r.categories.end() ? 0 : it->second.violations;
}

long compared(const ReplayResult& r, const std::string& category) {
  const auto it = r.categories.find(category);
  return it == r.categories.end() ? 0 : it->second.checks;
}

TEST(KeepawayCrossval, TheReadersParseTheReferenceSlice) {
  const rcss::ReferenceRun& run = noise_free_run();
  EXPECT_EQ(run.episodes.keepers, 3);
  EXPECT_EQ(run.episodes.takers, 2);
  EXPECT_EQ(run.episodes.length, 20.0);
  ASSERT_EQ(run.episodes.episodes.size(), 16u);
  EXPECT_EQ(run.episodes.episodes[1].start, 123);  // data/sayfix-nonoise-hand-20/ka.kwy
  EXPECT_EQ(run.episodes.episodes[1].end, 560);
  // Cycle 1 of the log: keeper 2 dashed, so its dash counter rose (the .rcg) and the
  // .rcl has its turn of cycle 0 and dashes after (see the files' first lines).
  const rcss::Show* s = run.game.at(1);
  ASSERT_NE(s, nullptr);
  EXPECT_DOUBLE_EQ(s->players[1].x, 9.4157);
  EXPECT_DOUBLE_EQ(s->players[1].vx, 0.0702);
  EXPECT_EQ(s->players[1].dashes, 125);
  EXPECT_TRUE(run.has_commands);
  // The server's own output has at most 4 digits after the point; the diagnostic build's
  // has a double's 17 significant digits.
  EXPECT_FALSE(run.game.full_precision);
  EXPECT_TRUE(full_precision_run().game.full_precision);
  EXPECT_DOUBLE_EQ(full_precision_run().game.at(1)->players[0].x, -7.1085925864835637);
}

TEST(KeepawayCrossval, NoiseFreeReplayAgreesWithinTheLogsRounding) {
  const ReplayResult r = replay_transitions(noise_free_run(), Params{}, false);
  EXPECT_GT(r.transitions, 3000);
  // Every command's physics and free travel within rounding (the bound: the log's 1e-4 /
  // 1e-3 deg rounding carried through the transition).
  for (const char* category :
       {"dash", "negative dash", "turn", "kick", "free ball travel", "free player"}) {
    EXPECT_GT(compared(r, category), 0) << category;
    EXPECT_EQ(violations(r, category), 0) << category;
  }
  // Collisions too, the chain of cycle 1061 included (the rounding box, sampled, ends it a
  // pass earlier in 9 % of draws, where the server did). Cycles within the rounding of an
  // overlap's onset are counted, not compared: 0.23 % here, which the full-precision log
  // decides (below).
  EXPECT_GT(compared(r, "collision"), 1000);
  EXPECT_EQ(violations(r, "collision"), 0);
  EXPECT_EQ(violations(r, "collision or kick onset"), 0);
  EXPECT_LE(static_cast<double>(r.ambiguous) / r.transitions, 0.003);
}

TEST(KeepawayCrossval, FullPrecisionReplayAgreesInEveryCategory) {
  // The diagnostic server's doubles leave only our single-precision positions as input
  // error: every category within it, and at most 0.1 % of cycles ambiguous (issue 36).
  const ReplayResult r = replay_transitions(full_precision_run(), Params{}, false);
  EXPECT_GT(r.transitions, 5000);
  for (const char* category : {"dash", "turn", "kick", "free ball travel", "collision"}) {
    EXPECT_GT(compared(r, category), 0) << category;
    EXPECT_EQ(violations(r, category), 0) << category;
  }
  EXPECT_TRUE(r.violations.empty());
  EXPECT_LE(static_cast<double>(r.ambiguous) / r.transitions, 0.001);
}

TEST(KeepawayCrossval, NoisyFullPrecisionReplayCarriesTheNoiseThroughCollisions) {
  const rcss::ReferenceRun run =
      rcss::read_reference_run(kFullPrecisionSlice / "fullprec-hand-20", true);
  const ReplayResult r = replay_transitions(run, Params{}, true);
  EXPECT_TRUE(r.violations.empty());
  EXPECT_GT(compared(r, "collision"), 200);
  // The logged position after a collision ranks among the sampled noise's as a draw of the
  // same distribution would (KS at the 1 % level, as the full check asks).
  ASSERT_TRUE(r.noise.count("collision position"));
  EXPECT_GT(r.noise.at("collision position").u.size(), 100u);
  EXPECT_GT(r.noise.at("collision position").ks_p, 0.01);
}

TEST(KeepawayCrossval, TheServersDropBallsReplayCycleByCycle) {
  // An Always Hold run's first 40 episodes hold its first drop ball (cycle 1155, the
  // .rcl's "(referee drop_ball)"): our referee's clearing, given the cycle's state and
  // commands, puts every cleared player where the server did, within the noise.
  rcss::ReferenceRun run = rcss::read_reference_run(kFullPrecisionSlice / "fullprec-hold-20", true);
  EXPECT_EQ(run.commands.drop_balls, (std::set<long>{1155}));
  const ReplayResult r = replay_transitions(run, Params{}, true);
  EXPECT_EQ(r.drop_balls, 1);
  EXPECT_TRUE(r.violations.empty());
  EXPECT_GE(compared(r, "drop-ball clearing"), 1);
  // Without the drop, the cleared players are metres from where our move leaves them.
  run.commands.drop_balls.clear();
  const ReplayResult missed = replay_transitions(run, Params{}, true);
  EXPECT_EQ(missed.drop_balls, 0);
  long at_the_drop = 0;
  for (const TransitionViolation& v : missed.violations) at_the_drop += v.cycle == 1154;
  EXPECT_GT(at_the_drop, 0);
}

TEST(KeepawayCrossval, ThePreV17DashFailsTheReplay) {
  // The check can fail: on v19 a (dash -100) does nothing; with min_dash_power -100 our
  // players step back where the server's stood still.
  Params p;
  p.server.min_dash_power = -100.0;
  const ReplayResult r = replay_transitions(noise_free_run(), p, false);
  EXPECT_GT(violations(r, "negative dash"), 50);
  ASSERT_FALSE(r.violations.empty());
  bool listed = false;
  for (const TransitionViolation& v : r.violations)
    listed |= v.category == "negative dash" && v.cycle > 0;
  EXPECT_TRUE(listed);
}

TEST(KeepawayCrossval, NoisyReplayFollowsTheServersNoiseModel) {
  const rcss::ReferenceRun run = rcss::read_reference_run(kSlice / "sayfix-hand-20", true);
  const ReplayResult r = replay_transitions(run, Params{}, true);
  for (const char* category : {"dash", "turn", "kick", "free ball travel"})
    EXPECT_EQ(violations(r, category), 0) << category;
  // The normalised noise is uniform (KS at the 1 % level, as the full check asks).
  for (const char* source : {"ball movement", "player movement", "turn"}) {
    ASSERT_TRUE(r.noise.count(source)) << source;
    EXPECT_GT(r.noise.at(source).u.size(), 200u) << source;
    EXPECT_GT(r.noise.at(source).ks_p, 0.01) << source;
  }
}

TEST(KeepawayCrossval, KsTestRejectsANonUniformSample) {
  std::vector<double> uniform, squared;
  for (int i = 0; i < 1000; ++i) {
    const double u = (i + 0.5) / 1000.0;
    uniform.push_back(u);
    squared.push_back(u * u);
  }
  double d = 0, p = 0;
  ks_uniform(uniform, d, p);
  EXPECT_LT(d, 0.001);
  EXPECT_GT(p, 0.99);
  ks_uniform(squared, d, p);
  EXPECT_NEAR(d, 0.25, 0.01);  // max of u - u^2
  EXPECT_LT(p, 1e-10);
}

// A file holding `text`, in a fresh temporary folder.
fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("testbed-xv-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

void expect_file_error(const std::function<void()>& read, const std::string& where) {
  try {
    read();
    ADD_FAILURE() << "no error; expected one naming " << where;
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
  }
}

// rcssserver 19's v5 player fields, none optional here (the reader checks every one).
constexpr const char* kRest = "(v h 360) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0))";

TEST(KeepawayCrossval, MalformedLogsNameTheFileAndLine) {
  const std::string show = std::string("(show 5 ((b) 1 2 0 0) ((l 1) 0 0x1 1 1 0 0 0 0 ") + kRest +
                           " ((r 1) 0 0x1 2 2 0 0 0 0 " + kRest + ")\n";
  // Every field is checked, the ones the replay does not use too (a damaged stamina).
  std::string damaged = show;
  damaged.replace(damaged.find("130600"), 6, "13o600");
  expect_file_error([&] { rcss::read_rcg(write_temp("s.rcg", "ULG5\n" + damaged + show), 1, 1); },
                    "s.rcg:2");
  const fs::path bad_number = write_temp("n.rcg", "ULG5\n(show 5 ((b) 1 x 0 0))\n" + show);
  expect_file_error([&] { rcss::read_rcg(bad_number, 1, 1); }, "n.rcg:2");
  const fs::path no_header = write_temp("h.rcg", show);
  expect_file_error([&] { rcss::read_rcg(no_header, 1, 1); }, "h.rcg:1");
  const fs::path missing = write_temp("m.rcg", "ULG5\n(show 4 ((b) 1 2 0 0))\n" + show);
  expect_file_error([&] { rcss::read_rcg(missing, 1, 1); }, "m.rcg:2");
  std::string earlier = show;
  earlier.replace(earlier.find("show 5"), 6, "show 4");
  const fs::path backwards = write_temp("b.rcg", "ULG5\n" + show + earlier);
  expect_file_error([&] { rcss::read_rcg(backwards, 1, 1); }, "b.rcg:3");
  // The last show cut short (a stopped server) is dropped, not an error.
  const fs::path cut = write_temp("c.rcg", "ULG5\n" + show + "(show 6 ((b) 1 2");
  EXPECT_EQ(rcss::read_rcg(cut, 1, 1).shows.size(), 1u);
  const fs::path kwy =
      write_temp("k.kwy", "# Keepers: 3\n# Takers: 2\n# Region: 20 x 20\n1 0 10 9 o\n");
  expect_file_error([&] { rcss::read_kwy(kwy); }, "k.kwy:4");
  const fs::path no_teams = write_temp("t.kwy", "1 0 10 10 o\n");
  expect_file_error([&] { rcss::read_kwy(no_teams); }, "t.kwy");
  const fs::path rcl = write_temp("r.rcl", "3,0\tRecv keepers_1: (dash x)\n");
  expect_file_error([&] { rcss::read_rcl(rcl, 3, 2); }, "r.rcl:1");
  const fs::path xz = write_temp("z.rcg.xz", "not xz at all");
  expect_file_error([&] { rcss::read_rcg(xz, 3, 2); }, "z.rcg.xz");
  expect_file_error([&] { rcss::read_reference_run(kSlice / "no-such-run", false); },
                    "no-such-run");
}

// A hand-made episode: keeper 0 kicks the ball away in step 1, keeper 1 has it from frame 3.
EpisodeFrames a_completed_pass() {
  EpisodeFrames e;
  e.keepers = 2;
  e.takers = 1;
  e.out = false;
  const Vec2 k0{0, 0}, k1{6, 0}, t{0, 5};
  const double ball_x[] = {0.5, 2.5, 4.5, 5.5, 5.6};
  for (double x : ball_x) {
    e.ball.push_back({x, 0});
    e.players.push_back({k0, k1, t});
  }
  e.kickers = {{0}, {}, {}, {}, {}};
  return e;
}

TEST(KeepawayCrossval, EpisodeStatisticsFollowTheirDefinitions) {
  const std::vector<StatisticValue> v = episode_statistics({a_completed_pass()});
  const auto value = [&](const std::string& name) {
    for (const StatisticValue& s : v)
      if (s.name == name) return s.ratio.mean();
    ADD_FAILURE() << "no statistic " << name;
    return -1.0;
  };
  EXPECT_DOUBLE_EQ(value("duration mean"), 0.5);
  EXPECT_DOUBLE_EQ(value("release outcome: keeper"), 1.0);
  EXPECT_DOUBLE_EQ(value("completed passes / s"), 2.0);          // one pass in 0.5 s
  EXPECT_DOUBLE_EQ(value("pass flight time (completed)"), 2.0);  // frame 1 to frame 3
  EXPECT_DOUBLE_EQ(value("keeper spread (mean pairwise distance)"), 6.0);
  // Frame 0 keeper 0 holds (taker 5 m away), frames 3 and 4 keeper 1 (sqrt 61 m).
  EXPECT_DOUBLE_EQ(value("nearest taker to holder while a keeper holds"),
                   (5.0 + 2.0 * std::sqrt(61.0)) / 3.0);
  // It ends with keeper 1 on the ball, which it never kicked.
  EXPECT_DOUBLE_EQ(value("end: keeper has ball"), 1.0);
  EXPECT_DOUBLE_EQ(value("loss rate: on reception (receiver never kicked)"), 2.0);
  EXPECT_DOUBLE_EQ(value("keeper kicks / episode"), 1.0);
  EXPECT_DOUBLE_EQ(value("pass length (completed)"), 5.0);  // frame 0's ball to frame 3's
  EXPECT_DOUBLE_EQ(value("release aim error (to best-aligned teammate)"), 0.0);
  EXPECT_DOUBLE_EQ(value("keeper possession spells / s"), 4.0);  // frame 0, frames 3-4
}

TEST(KeepawayCrossval, EpisodeStatisticsAreCompareDotPysOnTheSameLogs) {
  // The reference's own statistics tool (compare.py episode_stats), run on these slices,
  // wrote tests/data/keepaway-rcss/compare-py-statistics.json; ours must give the same
  // means and standard errors on the same logs, to rounding (its doubles printed by json).
  const Json expected = read_json_file(kSlice / "compare-py-statistics.json");
  long compared_values = 0;
  for (const char* folder : {"sayfix-hold-20", "sayfix-rand-20", "sayfix-hand-20"}) {
    const std::vector<StatisticValue> ours =
        episode_statistics(episodes_from_log(rcss::read_reference_run(kSlice / folder, false)));
    const Json& theirs = expected["runs"][folder];
    std::set<std::string> names;
    for (const StatisticValue& s : ours) {
      names.insert(s.name);
      // The duration and its split come from the .kwy (compare.py's `durations`); a
      // statistic with no event in the slice is NaN there (and left out of the file).
      if (s.name == "duration mean" || s.name == "out fraction" || s.ratio.den == 0) continue;
      if (is_ours_only(s.name)) continue;
      ASSERT_TRUE(theirs.contains(s.name)) << folder << ": " << s.name;
      const double mean = theirs[s.name]["mean"].get<double>();
      const double se = theirs[s.name]["se"].get<double>();
      EXPECT_NEAR(s.ratio.mean(), mean, 1e-9 * std::max(1.0, std::abs(mean)))
          << folder << ": " << s.name;
      EXPECT_NEAR(s.ratio.se(), se, 1e-6 * std::max(1.0, se)) << folder << ": " << s.name;
      ++compared_values;
    }
    // compare.py's three statistics of command execution need the server's counters;
    // every other one is ours.
    for (const auto& [name, value] : theirs.items()) {
      if (name.find("without an executed body command") == std::string::npos) {
        EXPECT_TRUE(names.count(name)) << folder << ": compare.py's " << name;
      }
    }
  }
  EXPECT_GT(compared_values, 150);
}

// The drop-ball statistic finds, from positions alone, every drop ball our referee made
// where the frames show it (from the second frame to the one before the last, which the
// test needs the next frame of), in a session of Always Hold episodes.
TEST(KeepawayCrossval, TheDropBallStatisticFindsTheReferees) {
  const Params p;
  KeepawayEpisode e(p);
  e.set_server_session(true);
  std::vector<EpisodeFrames> frames;
  long made = 0;
  for (std::size_t i = 0; i < 300; ++i) {
    KeepawayTrajectory t;
    e.record_to(&t);
    KeepawayBaselinePolicy policy(Baseline::always_hold, p, Rng::stream(8, {i, 1}));
    rollout(e, policy, {}, Rng::stream(8, {i}));
    frames.push_back(episode_from_trajectory(t));
    for (long c : e.drop_ball_cycles()) made += c >= 1 && c + 1 < frames.back().cycles();
  }
  ASSERT_GT(made, 0) << "no drop ball in 300 Always Hold episodes: nothing was checked";
  double found = -1;
  for (const StatisticValue& s : episode_statistics(frames))
    if (s.name == "drop balls / episode") found = s.ratio.num;
  EXPECT_EQ(found, static_cast<double>(made));
}

TEST(KeepawayCrossval, OurServerLogsReadBackAsTheEpisodes) {
  // Episodes written as rcssserver logs them, read back by the readers the replay uses,
  // give the statistics' frames of the recorded trajectories (positions to the log's 1e-4).
  const Params p;
  std::vector<ServerEpisode> logs;
  std::vector<EpisodeFrames> recorded;
  for (std::size_t i = 0; i < 4; ++i) {
    KeepawayEpisode e(p);
    ServerEpisode log;
    KeepawayTrajectory t;
    e.server_log_to(&log);
    e.record_to(&t);
    KeepawayBaselinePolicy policy(Baseline::hand_coded, p, Rng::stream(3, {i, 1}));
    rollout(e, policy, {}, Rng::stream(3, {i}));
    logs.push_back(std::move(log));
    recorded.push_back(episode_from_trajectory(t));
  }
  const fs::path dir = write_temp("x", "").parent_path() / "server-logs";
  write_rcssserver_logs(dir, p, logs);
  const rcss::ReferenceRun run = rcss::read_reference_run(dir, false);
  ASSERT_EQ(run.episodes.episodes.size(), 4u);
  // Our agents send a body command every cycle, so every player's counters rise from one
  // show to the next, or its kick missed the ball, which the server flags KICK_FAULT (0x4,
  // with KICK 0x2) without counting it: compare.py counts neither as a cycle without an
  // executed command. (The writer once flagged a missed kick as a good one.)
  long missed = 0;
  for (std::size_t t = 1; t < run.game.shows.size(); ++t) {
    const rcss::Show& before = run.game.shows[t - 1];
    const rcss::Show& now = run.game.shows[t];
    if (now.time != before.time + 1) continue;  // a new episode
    for (std::size_t i = 0; i < now.players.size(); ++i) {
      const rcss::LoggedPlayer& a = before.players[i];
      const rcss::LoggedPlayer& b = now.players[i];
      const long rose = (b.kicks - a.kicks) + (b.dashes - a.dashes) + (b.turns - a.turns);
      const bool fault = (b.state & 0x4u) != 0;
      EXPECT_EQ(rose == 0, fault) << "show " << now.time << " player " << i;
      if (fault) {
        EXPECT_EQ(b.state & 0x7u, 0x7u) << "show " << now.time << " player " << i;
      }
      missed += fault ? 1 : 0;
    }
  }
  EXPECT_GT(missed, 0) << "no missed kick in four hand-coded episodes: nothing was checked";
  const std::vector<EpisodeFrames> read = episodes_from_log(run);  // drops the first
  ASSERT_EQ(read.size(), 3u);
  for (std::size_t e = 0; e < 3; ++e) {
    const EpisodeFrames& a = read[e];
    const EpisodeFrames& b = recorded[e + 1];
    ASSERT_EQ(a.cycles(), b.cycles()) << e;
    EXPECT_EQ(a.out, b.out);
    EXPECT_EQ(a.kickers, b.kickers) << e;
    for (long f = 0; f < a.cycles(); ++f) {
      ASSERT_NEAR(a.ball[static_cast<std::size_t>(f)].x, b.ball[static_cast<std::size_t>(f)].x,
                  5.1e-5);
      ASSERT_NEAR(a.players[static_cast<std::size_t>(f)][4].y,
                  b.players[static_cast<std::size_t>(f)][4].y, 5.1e-5);
    }
  }
}

}  // namespace
}  // namespace testbed::keepaway
