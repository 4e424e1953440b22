#pragma once
// A batch of training runs (`testbed experiment`): an experiment spec names
// configurations (a train config file plus overrides), the runs per configuration, the
// seeds and the post-training tests, and plan_runs turns it, with a scale, into the
// resolved config of every run. Run r (1-based) of every configuration uses seed
// first_seed + r - 1, so configurations are compared on the same seeds.
//
//   [experiment]
//   name = "seed000-keepaway"
//   runs = 12
//   first_seed = 1
//   [tests]                      # keepaway: the champion protocol of every run
//   report_at = [1, 125, 250]    # and the baselines on each field (experiment dir)
//   host_games = 100
//   test_games = 1000
//   other_fields = [15, 25, 30]
//   baselines = ["random", "always-hold", "hand-coded"]
//   [[config]]
//   name = "sbb-diversity"
//   file = "keepaway-sbb.toml"   # relative to the spec
//   set = ["fitness.sharing=true"]
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace testbed::run {

struct ExperimentConfig {
  std::string name;
  std::filesystem::path file;
  std::vector<std::string> set;  // "key=value", as --set takes them
};

struct ExperimentTests {
  std::optional<std::vector<double>> report_at;
  std::optional<int> host_games, test_games;
  std::optional<std::vector<double>> other_fields;
  std::vector<std::string> baselines;  // keepaway baseline policies
};

struct ExperimentSpec {
  std::string source;  // the spec file, for messages
  std::string name;
  std::string description;
  int runs = 1;
  std::uint64_t first_seed = 1;
  ExperimentTests tests;
  std::vector<ExperimentConfig> configs;
};

// Parses and checks a spec (config files must exist; names unique and usable as
// directory names). ConfigError names `source` and the key.
ExperimentSpec parse_experiment_spec(const std::string& text, const std::string& source,
                                     const std::filesystem::path& spec_dir);

struct Scaling {
  double scale = 1.0;  // (0, 1]: generations, reporting points, test-game counts
  int runs = 0;        // > 0: overrides the spec's runs per configuration
};

struct PlannedRun {
  std::string name;    // <config>-run<NN>: its directory under DIR/runs
  std::string config;  // the configuration's name
  int index = 1;       // 1-based
  std::uint64_t seed = 1;
  std::string task, algorithm;
  std::string config_toml;  // resolved, scaled: the run's config.toml
};

// Every run of the experiment, run 1 of each configuration first; reads the config files.
std::vector<PlannedRun> plan_runs(const ExperimentSpec& spec, const Scaling& scaling);

// ceil(x * scale), at least 1: how the scale shrinks every count it touches.
int scaled_count(double x, double scale);
// A TOML array of reals, each as %.17g (what Config::set takes back unchanged).
std::string toml_array(const std::vector<double>& values);

}  // namespace testbed::run
