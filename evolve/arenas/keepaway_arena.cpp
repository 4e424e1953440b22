#include "evolve/arenas/keepaway_arena.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/rng.hpp"
#include "evolve/play/episode_stats.hpp"

namespace testbed::run {

namespace {

// Seed 000's champion protocol (keepaway_arena.hpp).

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

}  // namespace

std::vector<double> normalised_end_state(std::span<const double> e, const keepaway::Params& p) {
  const double diagonal = std::sqrt(p.length * p.length + p.width * p.width);
  std::vector<double> out(e.size());
  const std::size_t k = static_cast<std::size_t>(p.keepers);
  for (std::size_t i = 0; i < e.size(); ++i) {
    // Layout (state_vars.hpp end_state): [0] to centre, [1, K) to keepers, [K, 2K-1) to centre.
    const double range = (i >= 1 && i < k) ? diagonal : 0.5 * diagonal;
    out[i] = std::clamp(e[i] / range, 0.0, 1.0);
  }
  return out;
}

KeepawayArena::KeepawayArena(const keepaway::Params& params, const KeepawayFitness& fitness,
                             const Protocol& protocol, std::uint64_t seed, int threads)
    : task_(params), fitness_(fitness), protocol_(protocol), seed_(seed), threads_(threads) {}

Evaluation KeepawayArena::evaluate(const Contestants& who, int level, int generation,
                                   GamePool& pool) {
  std::vector<GameJob> jobs;
  for (std::size_t c = 0; c < who.size(); ++c) {
    const Id id = who.id(c);
    const auto& history = histories_[id];
    const int n = fitness_.sliding ? fitness_.games
                                   : std::min(fitness_.games,
                                              fitness_.history - static_cast<int>(history.size()));
    for (int g = 0; g < n; ++g)
      jobs.push_back(GameJob{c,
                             {},
                             stream_key(seed_, {kTrainGameStream, static_cast<std::uint64_t>(level),
                                                static_cast<std::uint64_t>(generation), id,
                                                static_cast<std::uint64_t>(g)})});
  }
  const std::vector<GameResult> results = pool.play(who, jobs);
  Evaluation e;
  tally(who, jobs, results, e);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    auto& history = histories_[who.id(jobs[i].contestant)];
    history.push_back(
        sbb::Game{results[i].outcome.reward,
                  normalised_end_state(results[i].outcome.terminal_state, task_.params())});
    if (static_cast<int>(history.size()) > fitness_.history) history.erase(history.begin());
  }
  std::vector<std::span<const sbb::Game>> spans;
  for (std::size_t c = 0; c < who.size(); ++c) {
    const auto& h = histories_.at(who.id(c));
    double sum = 0.0;
    for (const sbb::Game& g : h) sum += g.reward;
    e.score[who.id(c)] = h.empty() ? 0.0 : sum / static_cast<double>(h.size());
    spans.emplace_back(h);
  }
  if (fitness_.sharing && (level == 0 || fitness_.sharing_both_phases)) {
    const std::vector<double> shared = sbb::shared_fitness(spans, fitness_.share, threads_);
    for (std::size_t c = 0; c < who.size(); ++c) e.selection[who.id(c)] = shared[c];
  } else {
    e.selection = e.score;
  }
  return e;
}

void KeepawayArena::after_selection(const std::vector<Id>& removed, int, int) {
  for (Id id : removed) histories_.erase(id);
}

Json KeepawayArena::save() const {
  Json hosts = Json::array();
  for (const auto& [id, history] : histories_) {
    Json games = Json::array();
    for (const sbb::Game& g : history)
      games.push_back({{"reward", g.reward}, {"end_state", g.end_state}});
    hosts.push_back({{"host", id}, {"games", games}});
  }
  return Json{{"histories", hosts}};
}

void KeepawayArena::load(const Json& state, std::string_view source) {
  histories_.clear();
  const Json& hosts = json_field(state, "histories", source, "arena: ");
  if (!hosts.is_array()) json_error(source, "arena: 'histories' must be an array");
  const auto dims = static_cast<std::size_t>(task_.params().num_end_state_vars());
  for (const Json& h : hosts) {
    const auto id =
        static_cast<Id>(json_integer(json_field(h, "host", source, "arena: "), source, "arena host",
                                     1, std::numeric_limits<long>::max()));
    auto& history = histories_[id];
    for (const Json& g : json_field(h, "games", source, "arena: ")) {
      sbb::Game game;
      game.reward = json_number(json_field(g, "reward", source, "arena game: "), source,
                                "arena game reward", 0, 1e12);
      const Json& es = json_field(g, "end_state", source, "arena game: ");
      if (!es.is_array() || es.size() != dims)
        json_error(source, "arena game: 'end_state' must hold " + std::to_string(dims) + " values");
      for (const Json& v : es)
        game.end_state.push_back(json_number(v, source, "arena game end_state", 0, 1));
      history.push_back(std::move(game));
    }
    if (static_cast<int>(history.size()) > fitness_.history)
      json_error(source, "arena: a history is longer than fitness.history");
  }
}

bool KeepawayArena::reports_at(int generation) const {
  for (double g : protocol_.report_at)
    if (static_cast<int>(g) == generation) return true;
  return false;
}

Champion KeepawayArena::champion(const Contestants& who, int level, int generation,
                                 const Evaluation&, GamePool& pool) const {
  return keepaway_champion(who, level, generation, seed_, protocol_, pool);
}

std::string KeepawayArena::champion_line(const Json& report, Id id, int level,
                                         int generation) const {
  const Json& t = report["test"];
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "phase %d gen %d champion: host %llu, %d-game mean %.2f s; %d test games %.2f +- %.2f s",
      level + 1, generation, static_cast<unsigned long long>(id), protocol_.host_games,
      report["host_games_mean_s"].get<double>(), protocol_.test_games, t["mean"].get<double>(),
      t["stderr"].get<double>());
  return buf;
}

std::vector<std::string> KeepawayArena::measure_final(Champion& champion, const Contestants& who,
                                                      Cluster* cluster) const {
  std::vector<std::string> lines;
  if (protocol_.other_fields.empty()) return lines;
  champion.report["other_fields"] = keepaway_other_fields(
      who, champion.index, seed_, task_.params(), protocol_, threads_, cluster);
  for (const Json& f : champion.report["other_fields"]) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "  final champion on %g m field: %.2f +- %.2f s",
                  f["field_m"].get<double>(), f["mean"].get<double>(), f["stderr"].get<double>());
    lines.emplace_back(buf);
  }
  return lines;
}

}  // namespace testbed::run
