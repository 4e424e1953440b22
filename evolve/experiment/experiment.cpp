#include "evolve/experiment/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/names.hpp"
#include "evolve/training/toml_fields.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/training_learner.hpp"
#include "evolve/training/training_task.hpp"

namespace testbed::run {

namespace fs = std::filesystem;

namespace {

std::int64_t integer_value(const toml::table& t, const char* key, std::int64_t fallback,
                           std::int64_t lo, std::int64_t hi, const std::string& source,
                           const std::string& where) {
  const toml::node* n = t.get(key);
  if (n == nullptr) return fallback;
  if (!n->is_integer() || n->as_integer()->get() < lo || n->as_integer()->get() > hi)
    toml_fail(source, where + key,
              "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
  return n->as_integer()->get();
}

std::vector<double> reals_value(const toml::table& t, const char* key, const std::string& source,
                                const std::string& where) {
  const toml::array* a = t.get_as<toml::array>(key);
  if (a == nullptr) toml_fail(source, where + key, "must be an array of numbers");
  std::vector<double> out;
  for (const toml::node& n : *a) {
    const std::optional<double> v = n.value<double>();
    if (!v || !std::isfinite(*v)) toml_fail(source, where + key, "must be an array of numbers");
    out.push_back(*v);
  }
  return out;
}

std::vector<std::string> strings_value(const toml::table& t, const char* key,
                                       const std::string& source, const std::string& where) {
  std::vector<std::string> out;
  const toml::node* n = t.get(key);
  if (n == nullptr) return out;
  const toml::array* a = n->as_array();
  if (a == nullptr) toml_fail(source, where + key, "must be an array of strings");
  for (const toml::node& item : *a) {
    if (!item.is_string()) toml_fail(source, where + key, "must be an array of strings");
    out.push_back(item.as_string()->get());
  }
  return out;
}

bool usable_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  }) && name.front() != '.';
}

ExperimentTests read_tests(const toml::table& t, const std::string& source) {
  const std::string where = "tests.";
  toml_reject_unknown(t, {"report_at", "host_games", "test_games", "other_fields", "baselines"},
                      source, where);
  ExperimentTests tests;
  if (t.contains("report_at")) tests.report_at = reals_value(t, "report_at", source, where);
  if (t.contains("host_games"))
    tests.host_games =
        static_cast<int>(integer_value(t, "host_games", 1, 1, 1000000, source, where));
  if (t.contains("test_games"))
    tests.test_games =
        static_cast<int>(integer_value(t, "test_games", 1, 1, 100000000, source, where));
  if (t.contains("other_fields"))
    tests.other_fields = reals_value(t, "other_fields", source, where);
  tests.baselines = strings_value(t, "baselines", source, where);
  std::vector<std::string_view> allowed;
  std::string offered;  // "keepaway: random, always-hold, hand-coded"
  for (const TrainingTask* task : training_tasks()) {
    if (task->test_baselines.empty()) continue;
    allowed.insert(allowed.end(), task->test_baselines.begin(), task->test_baselines.end());
    offered += (offered.empty() ? "" : "; ") + std::string(task->name) + ": " +
               joined(task->test_baselines, ", ");
  }
  for (const std::string& b : tests.baselines)
    if (!index_of(allowed, b))
      toml_fail(source, where + "baselines",
                "'" + b + "' is not a baseline an experiment runs (" + offered + ")");
  return tests;
}

// The run's config: the file, the spec's tests and the configuration's own overrides,
// then the seed; `scale` applied last to what it shrinks.
std::string resolve_run_config(const ExperimentSpec& spec, const ExperimentConfig& c,
                               std::uint64_t seed, double scale, TrainConfig* out) {
  Config config = Config::load(c.file);
  const std::string from = spec.source + ", config '" + c.name + "'";
  // Only a task with a champion protocol has the keys tests.* set (others would reject them).
  ConfigReader probe(config);
  const TrainingTask& task = read_task(probe);
  if (task.apply_tests) task.apply_tests(config, spec.tests, from);
  for (const std::string& a : c.set) config.set(a, from + " set '" + a + "'");
  config.set("train.seed=" + std::to_string(seed), from + " (run seed)");
  TrainConfig t;
  {
    ConfigReader reader(config);
    t = read_train_config(reader);
    reader.finish();
  }
  if (scale < 1.0) {
    const std::string why = from + " scaled by --scale";
    config.set("train.generations=" + std::to_string(scaled_count(t.generations, scale)), why);
    if (t.task->scale_protocol) t.task->scale_protocol(config, t, scale, why);
  }
  ConfigReader reader(config);
  *out = read_train_config(reader);
  reader.finish();
  return reader.resolved_toml();
}

}  // namespace

std::string toml_array(const std::vector<double>& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", values[i]);
    s += (i ? ", " : "") + std::string(buf);
  }
  return s + "]";
}

int scaled_count(double x, double scale) {
  // The epsilon keeps 250 * 0.1 at 25 rather than rounding a 25.000000000000004 up.
  return std::max(1, static_cast<int>(std::ceil(x * scale - 1e-9)));
}

ExperimentSpec parse_experiment_spec(const std::string& text, const std::string& source,
                                     const fs::path& spec_dir) {
  const toml::table doc = parse_toml_document(text, source);
  toml_reject_unknown(doc, {"experiment", "tests", "config"}, source, "");
  ExperimentSpec spec;
  spec.source = source;
  const toml::table* e = doc.get_as<toml::table>("experiment");
  if (e == nullptr) toml_fail(source, "experiment", "missing table [experiment]");
  toml_reject_unknown(*e, {"name", "description", "runs", "first_seed"}, source, "experiment.");
  spec.name = toml_text(*e, "name", source, "experiment.", true);
  spec.description = toml_text(*e, "description", source, "experiment.", false);
  spec.runs = static_cast<int>(integer_value(*e, "runs", 1, 1, 100000, source, "experiment."));
  spec.first_seed = static_cast<std::uint64_t>(integer_value(
      *e, "first_seed", 1, 0, std::numeric_limits<std::int64_t>::max() / 2, source, "experiment."));
  if (const toml::table* t = doc.get_as<toml::table>("tests")) spec.tests = read_tests(*t, source);
  const toml::array* configs = doc.get_as<toml::array>("config");
  if (configs == nullptr || configs->empty())
    toml_fail(source, "config", "missing: give at least one [[config]] with name and file");
  std::set<std::string> names;
  for (std::size_t i = 0; i < configs->size(); ++i) {
    const std::string where = "config[" + std::to_string(i + 1) + "].";
    const toml::table* t = configs->get(i)->as_table();
    if (t == nullptr) toml_fail(source, "config", "each [[config]] must be a table");
    toml_reject_unknown(*t, {"name", "file", "set"}, source, where);
    ExperimentConfig c;
    c.name = toml_text(*t, "name", source, where, true);
    if (!usable_name(c.name))
      toml_fail(source, where + "name",
                "'" + c.name + "' must be letters, digits, '-', '_' or '.' (it names directories)");
    if (!names.insert(c.name).second)
      toml_fail(source, where + "name", "duplicate configuration name '" + c.name + "'");
    c.file = spec_dir / toml_text(*t, "file", source, where, true);
    if (!fs::is_regular_file(c.file))
      toml_fail(source, where + "file", "config file " + c.file.string() + " not found");
    c.set = strings_value(*t, "set", source, where);
    for (const std::string& a : c.set)
      if (a.find('=') == std::string::npos)
        toml_fail(source, where + "set", "'" + a + "' must be key=value");
    spec.configs.push_back(std::move(c));
  }
  return spec;
}

std::vector<PlannedRun> plan_runs(const ExperimentSpec& spec, const Scaling& scaling) {
  const int runs = scaling.runs > 0 ? scaling.runs : spec.runs;
  std::vector<PlannedRun> plan;
  // Run 1 of every configuration, then run 2 of every one, ...: a batch stopped early
  // still has as many runs of each configuration, give or take one.
  for (int r = 1; r <= runs; ++r) {
    for (const ExperimentConfig& c : spec.configs) {
      PlannedRun p;
      char name[32];
      std::snprintf(name, sizeof name, "-run%02d", r);
      p.name = c.name + name;
      p.config = c.name;
      p.index = r;
      p.seed = spec.first_seed + static_cast<std::uint64_t>(r - 1);
      TrainConfig t;
      p.config_toml = resolve_run_config(spec, c, p.seed, scaling.scale, &t);
      p.task = t.task->name;
      p.algorithm = t.learner->name;
      plan.push_back(std::move(p));
    }
  }
  return plan;
}

}  // namespace testbed::run
