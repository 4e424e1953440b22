#include "evolve/run/protocol.hpp"

#include <tuple>

#include "evolve/episode_stats.hpp"
#include "sims/acrobot/start_states.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::run {

namespace {

// Game g plays the stream (base, g).
std::vector<Outcome> play(const sbb::Team& team, Libraries libraries, int level, int games, std::uint64_t base,
                          GamePool& pool) {
  std::vector<GameJob> jobs;
  for (int g = 0; g < games; ++g) jobs.push_back(GameJob{&team, level, {}, stream_key(base, {static_cast<std::uint64_t>(g)})});
  std::vector<Outcome> outcomes;
  for (GameResult& r : pool.play(jobs, libraries)) outcomes.push_back(std::move(r.outcome));
  return outcomes;
}

}  // namespace

Champion keepaway_champion(const std::vector<sbb::Team>& teams, Libraries libraries, int level, int generation,
                           std::uint64_t seed, const Protocol& protocol, GamePool& pool) {
  const std::uint64_t protocol_key =
      stream_key(seed, {kProtocolStream, static_cast<std::uint64_t>(level), static_cast<std::uint64_t>(generation)});
  Champion best;
  double best_mean = -1.0;
  for (const sbb::Team& t : teams) {
    const EpisodeStats s = summarise(play(t, libraries, level, protocol.host_games, protocol_key, pool));
    if (s.mean > best_mean) {
      best_mean = s.mean;
      best.host = t.host_id;
    }
  }
  const sbb::Team& champion = *std::find_if(teams.begin(), teams.end(), [&](const sbb::Team& t) { return t.host_id == best.host; });
  const EpisodeStats test = summarise(play(champion, libraries, level, protocol.test_games, stream_key(seed, {kTestStream}), pool));
  best.report = Json{{"phase", level + 1},     {"generation", generation}, {"host", best.host},
                     {"host_games", protocol.host_games}, {"host_games_mean_s", best_mean}, {"test", to_json(test)}};
  return best;
}

Json keepaway_other_fields(const sbb::Team& champion, Libraries libraries, int level, std::uint64_t seed,
                           const keepaway::Params& trained_on, const Protocol& protocol, int threads) {
  Json out = Json::array();
  for (double side : protocol.other_fields) {
    keepaway::Params p = trained_on;
    p.length = p.width = side;
    const keepaway::KeepawayTask task(p);
    GamePool pool(task, threads);
    const EpisodeStats s = summarise(play(champion, libraries, level, protocol.test_games, stream_key(seed, {kTestStream}), pool));
    Json j = to_json(s);
    j["field_m"] = side;
    out.push_back(std::move(j));
  }
  return out;
}

Champion acrobot_champion(const std::vector<sbb::Team>& teams, Libraries libraries, int level,
                          const AcrobotArena& arena, const std::map<sbb::Id, double>& score, GamePool& pool) {
  const sbb::Team* best = nullptr;
  for (const sbb::Team& t : teams) {
    auto key = [&](const sbb::Team& x) { return std::make_tuple(arena.solved_share(x.host_id), score.at(x.host_id)); };
    if (!best || key(t) > key(*best)) best = &t;
  }
  const acrobot::Params& params = static_cast<const acrobot::AcrobotTask&>(arena.task()).params();
  std::vector<GameJob> jobs;
  auto add = [&](const acrobot::State& s) {
    const auto a = s.as_array();
    jobs.push_back(GameJob{best, level, {a.begin(), a.end()}, 0});
  };
  add(acrobot::hanging());
  for (const acrobot::State& s : acrobot::generalisation_starts()) add(s);
  const std::vector<GameResult> results = pool.play(jobs, libraries);
  const double limit = acrobot::kGeneralisationLimitS / params.decision_interval_s;
  int solved = 0;
  for (std::size_t i = 1; i < results.size(); ++i)
    solved += results[i].outcome.success && results[i].outcome.decisions <= limit + 1e-9;
  Champion c;
  c.host = best->host_id;
  const Outcome& hanging = results.front().outcome;
  c.report = Json{{"phase", level + 1},
                  {"host", c.host},
                  {"training_points_solved", arena.solved_share(c.host)},
                  {"fitness", score.at(c.host)},
                  {"hanging_decisions", hanging.decisions},
                  {"hanging_solved", hanging.success},
                  {"generalisation_solved", static_cast<double>(solved) / static_cast<double>(results.size() - 1)}};
  return c;
}

}  // namespace testbed::run
