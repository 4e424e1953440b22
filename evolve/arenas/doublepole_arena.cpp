#include "evolve/arenas/doublepole_arena.hpp"

#include <cstdio>
#include <limits>

#include "core/json_file.hpp"
#include "evolve/arenas/doublepole_generalisation.hpp"

namespace testbed::run {

using doublepole::kGeneralisationNeeded;
using doublepole::kLongTest;

DoublePoleArena::DoublePoleArena(const doublepole::Params& params) : task_(params) {}

int DoublePoleArena::long_test(const Contestants& who, std::size_t c) const {
  return doublepole_long_test(task_.params(), *who.policy(c, nullptr));
}

int DoublePoleArena::generalisation_test(const Contestants& who, std::size_t c) const {
  return doublepole_generalisation(task_.params(), [&] { return who.policy(c, nullptr); });
}

Evaluation DoublePoleArena::evaluate(const Contestants& who, int, int, GamePool& pool) {
  std::vector<GameJob> jobs;
  // One game each from the standard start; the task draws nothing at random (stream 0).
  for (std::size_t c = 0; c < who.size(); ++c) jobs.push_back(GameJob{c, {}, 0});
  const std::vector<GameResult> results = pool.play(who, jobs);
  Evaluation e;
  tally(who, jobs, results, e);
  for (std::size_t c = 0; c < who.size(); ++c)
    e.score[who.id(c)] = e.selection[who.id(c)] = results[c].outcome.reward;
  const long before = evaluations_;
  evaluations_ += static_cast<long>(who.size());
  if (solved_) return e;
  if (task_.params().velocities) {
    for (std::size_t c = 0; c < who.size(); ++c)
      if (results[c].outcome.success) {
        solved_ = Solved{who.id(c), before + static_cast<long>(c) + 1, -1};
        break;
      }
    return e;
  }
  // Without velocities: the generation's best (first of equals) takes both tests.
  std::size_t best = 0;
  for (std::size_t c = 1; c < who.size(); ++c)
    if (results[c].outcome.reward > results[best].outcome.reward) best = c;
  if (long_test(who, best) < kLongTest) return e;
  const int general = generalisation_test(who, best);
  if (general >= kGeneralisationNeeded)
    solved_ = Solved{who.id(best), before + static_cast<long>(who.size()), general};
  return e;
}

Champion DoublePoleArena::champion(const Contestants& who, int, int, const Evaluation& evaluation,
                                   GamePool&) const {
  Champion c;
  bool found = false;
  for (std::size_t i = 0; i < who.size(); ++i)
    if (solved_ && who.id(i) == solved_->host) {
      c.index = i;
      found = true;
    }
  if (!found)
    for (std::size_t i = 1; i < who.size(); ++i)
      if (evaluation.score.at(who.id(i)) > evaluation.score.at(who.id(c.index))) c.index = i;
  const Id id = who.id(c.index);
  // Without velocities the host that solved the run took both tests then (with velocities
  // it solved in its own evaluation, whose length is doublepole.max_decisions): the tests
  // are deterministic, so what they gave stands.
  const bool tested = found && solved_->generalisation >= 0;
  c.report = Json{{"host", id},
                  {"fitness", evaluation.score.at(id)},
                  {"balanced_decisions", tested ? kLongTest : long_test(who, c.index)},
                  {"generalisation_solved",
                   tested ? solved_->generalisation : generalisation_test(who, c.index)},
                  {"generalisation_starts", doublepole::generalisation_starts().size()},
                  {"solved", solved_.has_value()},
                  {"evaluations", evaluations_}};
  if (solved_) c.report["evaluations_to_solve"] = solved_->evaluations;
  return c;
}

std::string DoublePoleArena::champion_line(const Json& report, Id id, int, int) const {
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "champion: host %llu balances %d of %d decisions; %d of 625 generalisation "
      "starts; %s",
      static_cast<unsigned long long>(id), report["balanced_decisions"].get<int>(), kLongTest,
      report["generalisation_solved"].get<int>(),
      report.contains("evaluations_to_solve")
          ? ("solved after " + std::to_string(report["evaluations_to_solve"].get<long>()) +
             " evaluations")
                .c_str()
          : ("not solved in " + std::to_string(report["evaluations"].get<long>()) + " evaluations")
                .c_str());
  return buf;
}

Json DoublePoleArena::summary_fields() const {
  return Json{{"evaluations", evaluations_},
              {"evaluations_to_solve", solved_ ? Json(solved_->evaluations) : Json()}};
}

Json DoublePoleArena::save() const {
  Json j{{"evaluations", evaluations_}};
  if (solved_)
    j["solved"] = Json{{"host", solved_->host},
                       {"evaluations", solved_->evaluations},
                       {"generalisation", solved_->generalisation}};
  return j;
}

void DoublePoleArena::load(const Json& state, std::string_view source) {
  constexpr long kMax = std::numeric_limits<long>::max();
  evaluations_ = json_integer_field(state, "evaluations", source, "arena: ", 0, kMax);
  solved_.reset();
  if (!state.contains("solved")) return;
  const Json& s = json_field(state, "solved", source, "arena: ");
  solved_ = Solved{
      static_cast<Id>(json_integer_field(s, "host", source, "arena solved: ", 0, kMax)),
      json_integer_field(s, "evaluations", source, "arena solved: ", 1, kMax),
      static_cast<int>(json_integer_field(s, "generalisation", source, "arena solved: ", -1, 625))};
}

}  // namespace testbed::run
