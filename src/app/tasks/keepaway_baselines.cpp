// The keepaway baselines of an experiment (its spec's tests.baselines), each played on
// the field its first keepaway run trains on and on every other test field, with as many
// games as the champions' tests: the reference lines of the report's field-size chart.
#include <cstdio>

#include "app/keepaway_eval.hpp"
#include "app/tasks/keepaway.hpp"
#include "core/config.hpp"
#include "core/json_file.hpp"
#include "evolve/arenas/keepaway_baseline_policy.hpp"
#include "evolve/arenas/keepaway_settings.hpp"
#include "evolve/distribution/evaluate.hpp"
#include "evolve/play/episode_stats.hpp"
#include "evolve/training/train_config.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::cli {

namespace fs = std::filesystem;

void keepaway_experiment_baselines(const BaselinesRequest& r) {
  const auto& [dir, spec, run, threads, quiet] = r;
  const Config config = Config::parse(run.config_toml, run.name + " config");
  ConfigReader reader(config);
  const run::TrainConfig train = run::read_train_config(reader);
  const auto& trained = train.settings<run::KeepawaySettings>();
  std::vector<double> fields{trained.params.length};
  for (double f : trained.protocol.other_fields) fields.push_back(f);
  const int games = trained.protocol.test_games;

  const fs::path file = dir / "baselines.json";
  const Json settings{{"games", games},
                      {"seed", spec.first_seed},
                      {"fields_m", fields},
                      {"baselines", spec.tests.baselines}};
  if (fs::exists(file)) {
    const Json old = read_json_file(file);
    if (old.value("settings", Json()) == settings) return;
  }
  Json rows = Json::array();
  for (double side : fields) {
    keepaway::Params p = trained.params;
    p.length = p.width = side;
    const keepaway::KeepawayTask task(p);
    Json row{{"field_m", side}};
    for (const std::string& name : spec.tests.baselines) {
      const keepaway::Baseline baseline =
          keepaway::kBaselines.parse(name, "tests.baselines", "policy");
      // Episode i on the world stream (seed, i), as `testbed keepaway eval --seed` plays it.
      const PolicyFactory make = keepaway_baseline_factory(baseline, p, spec.first_seed);
      const EpisodeStats s = summarise(
          evaluate_episodes(task, make, static_cast<std::size_t>(games), spec.first_seed, threads));
      row[name] = to_json(s);
      if (!quiet)
        std::printf("baseline %s on %g m field: %.2f +- %.2f s over %d games\n", name.c_str(), side,
                    s.mean, s.se, games);
    }
    rows.push_back(std::move(row));
  }
  write_json_file(file, Json{{"format", "testbed-experiment-baselines"},
                             {"version", 1},
                             {"settings", settings},
                             {"fields", rows}});
}

}  // namespace testbed::cli
