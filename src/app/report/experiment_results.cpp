#include "app/report/experiment_results.hpp"

#include <fstream>

#include "app/report/report_task.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "evolve/play/policy_file.hpp"

namespace testbed::cli {

namespace fs = std::filesystem;

namespace {

void read_curve(const fs::path& file, RunResult& run) {
  std::ifstream in(file);
  if (!in) throw FileError(file.string() + ": cannot read");
  std::string line;
  for (long n = 1; std::getline(in, line); ++n) {
    const std::string where = file.string() + ":" + std::to_string(n);
    Json j;
    try {
      j = Json::parse(line);
    } catch (const Json::parse_error& e) {
      throw FileError(where + ": not JSON: " + e.what());
    }
    CurvePoint p;
    const int phase = static_cast<int>(json_integer_field(j, "phase", where, "", 1, 2));
    const int gen = static_cast<int>(json_integer_field(j, "generation", where, "", 1, 1L << 30));
    p.step = (phase - 1) * run.generations_per_phase + gen;
    p.sim_hours = json_number_field(j, "sim_hours", where, "", 0, 1e300);
    p.best = json_number_field(j, "best", where, "", -1e300, 1e300);
    run.curve.push_back(p);
  }
}

void read_summary(const Json& s, const fs::path& file, RunResult& run) {
  const std::string src = file.string();
  check_format(s, "testbed-run-summary", 1, src);
  run.finished = json_field(s, "status", src) == "finished";
  run.sim_hours = json_number_field(s, "sim_hours", src, "", 0, 1e300);
  run.wall_s = json_number_field(s, "wall_s", src, "", 0, 1e300);
  if (s.contains("provenance")) run.commit = s["provenance"].value("git_commit", "");
  for (const Json& r : json_field(s, "reports", src)) {
    if (r.contains("test")) {
      ChampionTest t;
      t.phase = r.at("phase").get<int>();
      t.generation = r.at("generation").get<int>();
      t.mean = r.at("test").at("mean").get<double>();
      t.stderr_ = r.at("test").at("stderr").get<double>();
      run.champions.push_back(t);
    }
    if (r.contains("final") && r.contains("other_fields"))
      for (const Json& f : r.at("other_fields"))
        run.other_fields[f.at("field_m").get<double>()] = f.at("mean").get<double>();
    if (r.contains("final") && r.contains("balanced_decisions")) {
      if (r.contains("evaluations_to_solve"))
        run.evaluations_to_solve = r.at("evaluations_to_solve").get<double>();
      run.generalisation_starts = r.at("generalisation_solved").get<int>();
    }
    if (r.contains("hanging_decisions")) {
      const double interval = r.value("decision_interval_s", 0.0);
      run.acrobot_reports.push_back(
          {static_cast<double>(r.at("hanging_decisions").get<long>()) * interval,
           r.at("hanging_solved").get<bool>(), r.at("generalisation_solved").get<double>()});
    }
    if (r.contains("final") && r.contains("hanging_decisions")) {
      if (r.at("hanging_solved").get<bool>())
        run.hanging_time_s = static_cast<double>(r.at("hanging_decisions").get<long>()) *
                             r.value("decision_interval_s", 0.0);
      run.generalisation_solved = r.at("generalisation_solved").get<double>();
    }
  }
}

void read_baselines(const fs::path& file, ExperimentResults& e) {
  if (!fs::exists(file)) return;
  const Json b = read_json_file(file);
  const std::string src = file.string();
  check_format(b, "testbed-experiment-baselines", 1, src);
  e.baseline_games = json_field(json_field(b, "settings", src), "games", src).get<int>();
  for (const Json& row : json_field(b, "fields", src)) {
    const double field = row.at("field_m").get<double>();
    for (const auto& [name, v] : row.items())
      if (name != "field_m")
        e.baselines[field][name] = {v.at("mean").get<double>(), v.at("stderr").get<double>()};
  }
}

}  // namespace

std::vector<const RunResult*> ExperimentResults::finished_runs(const std::string& config) const {
  std::vector<const RunResult*> out;
  for (const RunResult& r : runs)
    if (r.config == config && r.finished) out.push_back(&r);
  return out;
}

ExperimentResults load_experiment(const fs::path& dir) {
  const fs::path file = dir / "experiment.json";
  if (!fs::exists(file))
    throw FileError(file.string() + ": not found; is " + dir.string() +
                    " an experiment directory (testbed experiment --out)?");
  const Json x = read_json_file(file);
  const std::string src = file.string();
  check_format(x, "testbed-experiment", 1, src);
  ExperimentResults e;
  e.dir = dir;
  e.name = json_field(x, "name", src).get<std::string>();
  e.description = x.value("description", "");
  e.spec_file = x.value("spec_file", "");
  if (x.contains("provenance")) e.commit = x["provenance"].value("git_commit", "");
  if (x.contains("spec") && x["spec"].is_string())
    e.baselines_asked =
        Config::parse(x["spec"].get<std::string>(), src + " (its spec)").has("tests.baselines");
  e.scale = json_number_field(x, "scale", src, "", 0, 1);
  e.runs_per_config =
      static_cast<int>(json_integer_field(x, "runs_per_config", src, "", 1, 1L << 30));
  for (const Json& c : json_field(x, "configs", src))
    e.configs.push_back(c.at("name").get<std::string>());
  for (const Json& r : json_field(x, "runs", src)) {
    RunResult run;
    run.name = r.at("name").get<std::string>();
    run.config = r.at("config").get<std::string>();
    run.seed = r.at("seed").get<unsigned long long>();
    const std::string task = r.at("task").get<std::string>();
    e.task = e.task.empty() || e.task == task ? task : "mixed";
    e.algorithm_of[run.config] = r.at("algorithm").get<std::string>();
    const fs::path run_dir = dir / "runs" / run.name;
    if (fs::exists(run_dir / "summary.json")) {
      try {
        const Json s = read_json_file(run_dir / "summary.json");
        run.generations_per_phase = s.value("generations_per_level", 0);
        read_summary(s, run_dir / "summary.json", run);
        const Config config = Config::load(run_dir / "config.toml");
        ConfigReader reader(config);
        if (const ReportTask* t = find_report_task(task); t && t->trained_field)
          run.trained_field = t->trained_field(reader);
        if (fs::exists(run_dir / "generations.jsonl"))
          read_curve(run_dir / "generations.jsonl", run);
        if (run.finished && fs::exists(run_dir / "champion.json"))
          for (const auto& [name, value] :
               read_policy_file(run_dir / "champion.json").policy->sizes())
            run.sizes[name] = value;
      } catch (const Json::exception& ex) {
        throw FileError(run_dir.string() + ": malformed run files: " + ex.what());
      }
    }
    e.runs.push_back(std::move(run));
  }
  read_baselines(dir / "baselines.json", e);
  return e;
}

}  // namespace testbed::cli
