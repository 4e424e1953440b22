#include "evolve/run/run_state.hpp"

#include <limits>

#include "evolve/sbb/population_json.hpp"

namespace testbed::run {

namespace {
constexpr long kMax = std::numeric_limits<long>::max();
}

void save_checkpoint(const std::filesystem::path& file, const RunState& s, const std::string& config_hash) {
  Json libraries = Json::array();
  for (const sbb::Population& p : s.libraries) libraries.push_back(sbb::population_to_json(p, false));
  Json archive = Json::array();
  for (const auto& point : s.archive.points()) archive.push_back(point);
  write_json_file(file, Json{{"format", "testbed-checkpoint"},
                             {"version", kCheckpointVersion},
                             {"config_hash", config_hash},
                             {"level", s.level},
                             {"generation", s.generation},
                             {"finished", s.finished},
                             {"next_host_id", s.ids.next_host},
                             {"next_symbiont_id", s.ids.next_symbiont},
                             {"counters",
                              {{"games", s.counters.games},
                               {"decisions", s.counters.decisions},
                               {"simulated_s", s.counters.simulated_s},
                               {"wall_s", s.counters.wall_s}}},
                             {"libraries", libraries},
                             {"population", sbb::population_to_json(s.population, true)},
                             {"profile_archive", archive},
                             {"arena", s.arena},
                             {"reports", s.reports}});
}

RunState load_checkpoint(const std::filesystem::path& file, const std::string& config_hash, int registers, int inputs,
                         int num_actions, int profile_points) {
  const std::string src = file.string();
  const Json doc = read_json_file(file);
  check_format(doc, "testbed-checkpoint", kCheckpointVersion, src);
  if (json_field(doc, "config_hash", src) != config_hash)
    json_error(src, "'config_hash' does not match the run's config.toml (was the config edited after the run started?)");
  RunState s;
  s.level = static_cast<int>(json_integer(json_field(doc, "level", src), src, "level", 0, 1));
  s.generation = static_cast<int>(json_integer(json_field(doc, "generation", src), src, "generation", 0, 1L << 30));
  const Json& finished = json_field(doc, "finished", src);
  if (!finished.is_boolean()) json_error(src, "'finished' must be true or false");
  s.finished = finished.get<bool>();
  s.ids.next_host = static_cast<sbb::Id>(json_integer(json_field(doc, "next_host_id", src), src, "next_host_id", 1, kMax));
  s.ids.next_symbiont = static_cast<sbb::Id>(json_integer(json_field(doc, "next_symbiont_id", src), src, "next_symbiont_id", 1, kMax));
  const Json& c = json_field(doc, "counters", src);
  s.counters.games = json_integer(json_field(c, "games", src, "counters: "), src, "counters.games", 0, kMax);
  s.counters.decisions = json_integer(json_field(c, "decisions", src, "counters: "), src, "counters.decisions", 0, kMax);
  s.counters.simulated_s = json_number(json_field(c, "simulated_s", src, "counters: "), src, "counters.simulated_s", 0, 1e300);
  s.counters.wall_s = json_number(json_field(c, "wall_s", src, "counters: "), src, "counters.wall_s", 0, 1e300);
  const Json& libs = json_field(doc, "libraries", src);
  if (!libs.is_array() || static_cast<int>(libs.size()) != s.level)
    json_error(src, "'libraries' must hold one frozen level per level below 'level'");
  int actions = num_actions;
  for (std::size_t l = 0; l < libs.size(); ++l) {
    s.libraries.push_back(sbb::population_from_json(libs[l], static_cast<int>(l), actions, registers, inputs, src,
                                                    "libraries[" + std::to_string(l) + "]: "));
    actions = static_cast<int>(s.libraries.back().hosts.size());
    if (actions < 2) json_error(src, "libraries[" + std::to_string(l) + "]: a library needs at least 2 hosts");
  }
  s.population = sbb::population_from_json(json_field(doc, "population", src), s.level, actions, registers, inputs, src,
                                           "population: ");
  const std::vector<sbb::Id> ids_in_use = [&] {
    std::vector<sbb::Id> v;
    for (const auto& h : s.population.hosts) v.push_back(h.id);
    return v;
  }();
  for (sbb::Id id : ids_in_use)
    if (id >= s.ids.next_host) json_error(src, "'next_host_id' is not above every host id");
  for (const auto& [id, sym] : s.population.symbionts)
    if (id >= s.ids.next_symbiont) json_error(src, "'next_symbiont_id' is not above every symbiont id");
  s.archive = sbb::ProfileArchive(profile_points);
  const Json& archive = json_field(doc, "profile_archive", src);
  if (!archive.is_array()) json_error(src, "'profile_archive' must be an array of states");
  for (const Json& point : archive) {
    if (!point.is_array() || static_cast<int>(point.size()) != inputs)
      json_error(src, "profile_archive: every state must hold " + std::to_string(inputs) + " numbers");
    std::vector<double> v;
    for (const Json& x : point) v.push_back(json_number(x, src, "profile_archive value", -1e300, 1e300));
    s.archive.add(v);
  }
  s.arena = json_field(doc, "arena", src);
  s.reports = json_field(doc, "reports", src);
  if (!s.reports.is_array()) json_error(src, "'reports' must be an array");
  return s;
}

}  // namespace testbed::run
