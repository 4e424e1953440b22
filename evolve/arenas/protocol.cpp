#include "evolve/arenas/protocol.hpp"

#include <tuple>

#include "evolve/arenas/acrobot_generalisation.hpp"
#include "evolve/play/episode_stats.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::run {

namespace {

// Contestant `index` plays game g on the stream (base, g).
std::vector<Outcome> play(const Contestants& who, std::size_t index, int games, std::uint64_t base,
                          GamePool& pool) {
  std::vector<GameJob> jobs;
  for (int g = 0; g < games; ++g)
    jobs.push_back(GameJob{index, {}, stream_key(base, {static_cast<std::uint64_t>(g)})});
  std::vector<Outcome> outcomes;
  for (GameResult& r : pool.play(who, jobs)) outcomes.push_back(std::move(r.outcome));
  return outcomes;
}

}  // namespace

Champion keepaway_champion(const Contestants& who, int level, int generation, std::uint64_t seed,
                           const Protocol& protocol, GamePool& pool) {
  const std::uint64_t protocol_key = stream_key(
      seed,
      {kProtocolStream, static_cast<std::uint64_t>(level), static_cast<std::uint64_t>(generation)});
  Champion best;
  double best_mean = -1.0;
  for (std::size_t c = 0; c < who.size(); ++c) {
    const EpisodeStats s = summarise(play(who, c, protocol.host_games, protocol_key, pool));
    if (s.mean > best_mean) {
      best_mean = s.mean;
      best.index = c;
    }
  }
  const EpisodeStats test =
      summarise(play(who, best.index, protocol.test_games, stream_key(seed, {kTestStream}), pool));
  best.report = Json{{"phase", level + 1},
                     {"generation", generation},
                     {"host", who.id(best.index)},
                     {"host_games", protocol.host_games},
                     {"host_games_mean_s", best_mean},
                     {"test", to_json(test)}};
  return best;
}

Json keepaway_other_fields(const Contestants& who, std::size_t index, std::uint64_t seed,
                           const keepaway::Params& trained_on, const Protocol& protocol,
                           int threads, Cluster* cluster) {
  Json out = Json::array();
  for (double side : protocol.other_fields) {
    keepaway::Params p = trained_on;
    p.length = p.width = side;
    const keepaway::KeepawayTask task(p);
    GamePool pool(task, threads, cluster);
    Json j = to_json(
        summarise(play(who, index, protocol.test_games, stream_key(seed, {kTestStream}), pool)));
    j["field_m"] = side;
    out.push_back(std::move(j));
  }
  return out;
}

Champion acrobot_champion(const Contestants& who, const AcrobotArena& arena,
                          const std::map<std::uint64_t, double>& score) {
  std::size_t best = 0;
  auto key = [&](std::size_t c) {
    return std::make_tuple(arena.solved_share(who.id(c)), score.at(who.id(c)));
  };
  for (std::size_t c = 1; c < who.size(); ++c)
    if (key(c) > key(best)) best = c;
  const acrobot::Params& params = arena.params();
  const GeneralisationResult g =
      acrobot_generalisation(params, [&] { return who.policy(best, nullptr); });
  Champion c;
  c.index = best;
  const Id id = who.id(best);
  c.report = Json{{"host", id},
                  {"fitness", score.at(id)},
                  {"hanging_decisions", g.hanging.decisions},
                  {"hanging_solved", g.hanging.success},
                  {"generalisation_solved", g.solved_share()},
                  {"generalisation_mean_time_s", g.mean_time_s},
                  {"decision_interval_s", params.decision_interval_s}};
  if (arena.played_points(id)) c.report["training_points_solved"] = arena.solved_share(id);
  return c;
}

}  // namespace testbed::run
