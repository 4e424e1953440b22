#include "evolve/arenas/acrobot_arena.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "evolve/arenas/acrobot_generalisation.hpp"
#include "evolve/sbb/sharing.hpp"

namespace testbed::run {

namespace {
acrobot::PointPopulation initial_points(int size, std::uint64_t seed) {
  Rng rng = Rng::stream(seed, {kPointStream, 0, 0});
  return acrobot::PointPopulation(size, rng);
}
constexpr std::uint64_t kHangingPoint = 0;
// Seed 001's champion protocol (acrobot_arena.hpp).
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

}  // namespace

AcrobotArena::AcrobotArena(const acrobot::Params& params, const AcrobotFitness& fitness,
                           std::uint64_t seed)
    : task_(params), fitness_(fitness), seed_(seed), points_(initial_points(fitness.points, seed)) {
  for (int i = 0; i < fitness.points; ++i) point_ids_.push_back(next_point_id_++);
}

Evaluation AcrobotArena::evaluate(const Contestants& who, int, int, GamePool& pool) {
  std::vector<GameJob> jobs;
  std::vector<std::uint64_t> job_point;
  for (std::size_t c = 0; c < who.size(); ++c) {
    const Id id = who.id(c);
    const auto& seen = outcomes_[id];
    auto add = [&](std::uint64_t point, const acrobot::State& s) {
      if (seen.contains(point)) return;
      const auto a = s.as_array();
      // The acrobot is deterministic; the stream is passed for the interface's sake.
      jobs.push_back(
          GameJob{c, {a.begin(), a.end()}, stream_key(seed_, {kTrainGameStream, id, point})});
      job_point.push_back(point);
    };
    add(kHangingPoint, acrobot::hanging());
    for (std::size_t k = 0; k < point_ids_.size(); ++k) add(point_ids_[k], points_.points()[k]);
  }
  const std::vector<GameResult> results = pool.play(who, jobs);
  Evaluation e;
  tally(who, jobs, results, e);
  for (std::size_t i = 0; i < jobs.size(); ++i)
    outcomes_[who.id(jobs[i].contestant)][job_point[i]] =
        static_cast<int>(results[i].outcome.decisions);
  for (std::size_t c = 0; c < who.size(); ++c) e.score[who.id(c)] = eq2(who.id(c));
  if (!fitness_.competitive) {
    e.selection = e.score;
    return e;
  }
  // G in [0, 1]: 1 for a goal at once, 0 for never.
  const double m = task_.params().max_decisions;
  std::vector<std::vector<double>> g;
  for (std::size_t c = 0; c < who.size(); ++c) {
    const auto& o = outcomes_.at(who.id(c));
    std::vector<double> row{(m - o.at(kHangingPoint)) / m};
    for (std::uint64_t id : point_ids_) row.push_back((m - o.at(id)) / m);
    g.push_back(std::move(row));
  }
  const std::vector<double> shared = sbb::competitive_fitness(g, fitness_.alpha);
  for (std::size_t c = 0; c < who.size(); ++c) e.selection[who.id(c)] = shared[c];
  return e;
}

double AcrobotArena::eq2(Id host) const {
  const auto& o = outcomes_.at(host);
  const double m = task_.params().max_decisions;
  double sum = 0.0;
  for (std::uint64_t id : point_ids_) sum += m - o.at(id);
  // With no point population (the ablation) only the hanging term is left.
  const double points = point_ids_.empty() ? 0.0 : sum / static_cast<double>(point_ids_.size());
  return (m - o.at(kHangingPoint)) + points;
}

double AcrobotArena::solved_share(Id host) const {
  auto it = outcomes_.find(host);
  if (it == outcomes_.end()) return 0.0;
  const int m = task_.params().max_decisions;
  int solved = 0, total = 0;
  for (const auto& [point, decisions] : it->second) {
    ++total;
    solved += decisions < m;
  }
  return total > 0 ? static_cast<double>(solved) / total : 0.0;
}

void AcrobotArena::after_selection(const std::vector<Id>& removed, int level, int generation) {
  for (Id id : removed) outcomes_.erase(id);
  Rng rng = Rng::stream(seed_, {kPointStream, static_cast<std::uint64_t>(level) + 1,
                                static_cast<std::uint64_t>(generation)});
  for (int k : points_.replace(fitness_.point_gap, rng)) {
    const std::uint64_t old = point_ids_[static_cast<std::size_t>(k)];
    for (auto& [host, o] : outcomes_) o.erase(old);
    point_ids_[static_cast<std::size_t>(k)] = next_point_id_++;
  }
}

Json AcrobotArena::save() const {
  Json points = Json::array();
  for (std::size_t k = 0; k < point_ids_.size(); ++k) {
    const auto& s = points_.points()[k];
    points.push_back({{"id", point_ids_[k]}, {"state", s.as_array()}});
  }
  Json outcomes = Json::array();
  for (const auto& [host, o] : outcomes_) {
    Json entries = Json::array();
    for (const auto& [point, d] : o) entries.push_back({point, d});
    outcomes.push_back({{"host", host}, {"outcomes", entries}});
  }
  return Json{{"points", points}, {"next_point_id", next_point_id_}, {"outcomes", outcomes}};
}

void AcrobotArena::load(const Json& state, std::string_view source) {
  const Json& points = json_field(state, "points", source, "arena: ");
  if (!points.is_array() || static_cast<int>(points.size()) != fitness_.points)
    json_error(source, "arena: 'points' must hold fitness.points = " +
                           std::to_string(fitness_.points) + " points");
  std::vector<acrobot::State> states;
  point_ids_.clear();
  for (const Json& p : points) {
    point_ids_.push_back(static_cast<std::uint64_t>(
        json_integer(json_field(p, "id", source, "arena point: "), source, "arena point id", 1,
                     std::numeric_limits<long>::max())));
    const Json& s = json_field(p, "state", source, "arena point: ");
    if (!s.is_array() || s.size() != 4)
      json_error(source, "arena point: 'state' must hold 4 numbers");
    std::array<double, 4> a{};
    for (std::size_t i = 0; i < 4; ++i)
      a[i] = json_number(s[i], source, "arena point state", -1e6, 1e6);
    states.push_back(acrobot::State::from_array(a));
  }
  points_ = acrobot::PointPopulation(std::move(states));
  next_point_id_ = static_cast<std::uint64_t>(
      json_integer(json_field(state, "next_point_id", source, "arena: "), source, "next_point_id",
                   1, std::numeric_limits<long>::max()));
  outcomes_.clear();
  for (const Json& h : json_field(state, "outcomes", source, "arena: ")) {
    auto& o =
        outcomes_[static_cast<Id>(json_integer(json_field(h, "host", source, "arena: "), source,
                                               "arena host", 1, std::numeric_limits<long>::max()))];
    for (const Json& entry : json_field(h, "outcomes", source, "arena: ")) {
      if (!entry.is_array() || entry.size() != 2)
        json_error(source, "arena: an outcome must be [point id, decisions]");
      o[static_cast<std::uint64_t>(json_integer(entry[0], source, "arena outcome point", 0,
                                                std::numeric_limits<long>::max()))] =
          static_cast<int>(json_integer(entry[1], source, "arena outcome decisions", 0,
                                        task_.params().max_decisions));
    }
  }
}

// Seed 001 reports the champion of each level only, at its last generation.
bool AcrobotArena::reports_at(int) const { return false; }

Champion AcrobotArena::champion(const Contestants& who, int, int, const Evaluation& evaluation,
                                GamePool&) const {
  return acrobot_champion(who, *this, evaluation.score);
}

std::string AcrobotArena::champion_line(const Json& report, Id id, int level, int) const {
  const std::string points = report.contains("training_points_solved")
                                 ? "solves " +
                                       std::to_string(static_cast<int>(std::lround(
                                           100 * report["training_points_solved"].get<double>()))) +
                                       " % of training points; "
                                 : "";
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "level %d champion: host %llu %shanging %s in %lld decisions; %.0f %% of "
                "generalisation starts",
                level, static_cast<unsigned long long>(id), points.c_str(),
                report["hanging_solved"].get<bool>() ? "solved" : "not solved",
                static_cast<long long>(report["hanging_decisions"].get<std::int64_t>()),
                100 * report["generalisation_solved"].get<double>());
  return buf;
}

std::vector<std::string> AcrobotArena::measure_final(Champion&, const Contestants&,
                                                     Cluster*) const {
  return {};
}

}  // namespace testbed::run
