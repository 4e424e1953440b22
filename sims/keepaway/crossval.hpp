#pragma once
// The keepaway cross-validation suite against rcssserver 19 (`testbed crossval keepaway`):
// the transition replay of the noise-free and the noisy reference logs (physics, cycle by
// cycle; transition_replay.hpp) and the episode statistics of the three baselines computed
// from the reference game logs and from our own episodes (episode_stats.hpp).
//
// The reference folder holds one folder per run, as shared/reference/keepaway-rcss/data
// does: sayfix-nonoise-hand-20 (no movement, kick or turn noise; .rcl), sayfix-hand-20
// (v19 noise; .rcl), and sayfix-{hold,rand,hand}-20 for the statistics. The full-precision
// folder (results/rcss-full-precision) holds the same two kinds of run from a diagnostic
// server build that prints every position, velocity and angle as a full double:
// fullprec-nonoise-hand-20 and fullprec-hand-20. Which side of a threshold (an overlap's
// onset, the kickable distance) the server was on is decided there, not by the 1e-4
// rounding of the published logs.
//
// The restricted-vision suite (`restricted`, issue 37) reads another reference folder:
// see-hold-20, see-rand-20 and see-hand-20, runs of the server's 90-degree view cone by a
// diagnostic player that logs every see (see.log): each see against our model, message by
// message (see_crossval.hpp), and the three baselines' episode statistics under our
// restricted vision, with each mean duration within 10 % of the server's and each share
// of episodes ending out of bounds within 10 points.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sims/check.hpp"
#include "sims/keepaway/episode_stats.hpp"
#include "sims/keepaway/params.hpp"
#include "sims/keepaway/see_crossval.hpp"
#include "sims/keepaway/transition_replay.hpp"

namespace testbed::keepaway {

struct CrossvalOptions {
  std::filesystem::path reference;       // the folder of run folders
  std::filesystem::path full_precision;  // the folder of the full-precision runs
  Params params;                         // our task: profile, min_dash_power, ... (3v2, 20 x 20)
  long max_transitions = 0;              // per replayed log; 0 = all
  long our_episodes = 1000;              // our episodes per baseline for the statistics
  bool statistics = true;
  bool restricted = false;  // the restricted-vision suite (reference: its folder of runs)
  int threads = 1;
};

struct StatisticRow {
  std::string policy, name, unit;
  double ref = 0, ref_se = 0, ours = 0, ours_se = 0;
  double z = 0, p = 1, p_holm = 1;
  std::string note;
};

struct CheckedSees {
  std::string name;  // the run's folder
  SeeCheck result;
};

struct ReplayedLog {
  std::string name;  // the run's folder
  bool noisy = false, full_precision = false;
  ReplayResult result;
};

struct CrossvalReport {
  std::vector<Check> checks;
  std::vector<ReplayedLog> replays;  // full precision (noise-free, noisy), then rounded
  std::vector<CheckedSees> sees;     // the restricted suite's runs
  std::vector<StatisticRow> statistics;
  long transition_cycles() const;  // over every replayed log
  bool pass() const;
};

// Our own episodes of a baseline ("always-hold", "random", "hand-coded"), recorded: the
// caller plays them (the behaviours' policies live above this library).
using OurEpisodes = std::function<std::vector<EpisodeFrames>(const std::string& policy, long n)>;

CrossvalReport run_keepaway_crossval(const CrossvalOptions& options, const OurEpisodes& ours);

Json to_json(const CrossvalReport& report);

}  // namespace testbed::keepaway
