#include "evolve/training/run_state.hpp"

#include <limits>

namespace testbed::run {

namespace {
constexpr long kMax = std::numeric_limits<long>::max();
}

void save_checkpoint(const std::filesystem::path& file, const RunState& s,
                     const std::string& config_hash) {
  write_json_file(file, Json{{"format", "testbed-checkpoint"},
                             {"version", kCheckpointVersion},
                             {"config_hash", config_hash},
                             {"level", s.level},
                             {"generation", s.generation},
                             {"finished", s.finished},
                             {"counters",
                              {{"games", s.counters.games},
                               {"decisions", s.counters.decisions},
                               {"simulated_s", s.counters.simulated_s},
                               {"wall_s", s.counters.wall_s}}},
                             {"learner", s.learner},
                             {"arena", s.arena},
                             {"reports", s.reports}});
}

RunState load_checkpoint(const std::filesystem::path& file, const std::string& config_hash) {
  return checkpoint_state(read_json_file(file), file.string(), config_hash);
}

RunState checkpoint_state(const Json& doc, const std::string& src, const std::string& config_hash) {
  check_format(doc, "testbed-checkpoint", kCheckpointVersion, src);
  if (json_field(doc, "config_hash", src) != config_hash)
    json_error(src,
               "'config_hash' does not match the run's config.toml (was the config edited after "
               "the run started?)");
  RunState s;
  s.level = static_cast<int>(json_integer(json_field(doc, "level", src), src, "level", 0, 1));
  s.generation = static_cast<int>(
      json_integer(json_field(doc, "generation", src), src, "generation", 0, 1L << 30));
  s.finished = json_boolean(json_field(doc, "finished", src), src, "'finished'");
  const Json& c = json_field(doc, "counters", src);
  s.counters.games =
      json_integer(json_field(c, "games", src, "counters: "), src, "counters.games", 0, kMax);
  s.counters.decisions = json_integer(json_field(c, "decisions", src, "counters: "), src,
                                      "counters.decisions", 0, kMax);
  s.counters.simulated_s = json_number(json_field(c, "simulated_s", src, "counters: "), src,
                                       "counters.simulated_s", 0, 1e300);
  s.counters.wall_s =
      json_number(json_field(c, "wall_s", src, "counters: "), src, "counters.wall_s", 0, 1e300);
  s.learner = json_field(doc, "learner", src);
  s.arena = json_field(doc, "arena", src);
  s.reports = json_field(doc, "reports", src);
  if (!s.learner.is_object() || !s.arena.is_object())
    json_error(src, "'learner' and 'arena' must be objects");
  if (!s.reports.is_array()) json_error(src, "'reports' must be an array");
  return s;
}

}  // namespace testbed::run
