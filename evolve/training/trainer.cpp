#include "evolve/training/trainer.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/json_file.hpp"
#include "core/stats.hpp"
#include "evolve/training/reporters.hpp"
#include "evolve/training/run_directory.hpp"
#include "evolve/training/run_state.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/training_learner.hpp"
#include "evolve/training/training_task.hpp"
#include "sims/library_versions.hpp"

namespace testbed::run {

namespace fs = std::filesystem;

namespace {

struct ParsedConfig {
  TrainConfig train;
  Json task_keys;  // the task's own keys (keepaway.* or acrobot.*) and their values
};

ParsedConfig parse_config(const std::string& text, const std::string& source) {
  const Config config = Config::parse(text, source);
  ConfigReader reader(config);
  ParsedConfig p{read_train_config(reader, ConfigSource::run_directory), Json::object()};
  reader.finish();
  const std::string prefix = std::string(p.train.task->name) + ".";
  for (const auto& [key, value] : reader.resolved())
    if (key.starts_with(prefix)) std::visit([&](const auto& v) { p.task_keys[key] = v; }, value);
  return p;
}

class Trainer : public GenerationContext {
 public:
  // `dir`: the run directory on rank 0 (or the only process); null on the other ranks,
  // which write nothing and report nothing.
  Trainer(ParsedConfig config, std::string config_hash, const TrainOptions& options,
          const RunDirectory* dir)
      : c_(std::move(config.train)),
        task_keys_(std::move(config.task_keys)),
        hash_(std::move(config_hash)),
        opt_(options),
        arena_(c_.task->make_arena(c_, options.threads)),
        pool_(arena_->task(), options.threads, options.cluster),
        learner_(c_.learner->make(c_, arena_->task())),
        dir_(dir) {
    if (dir_ == nullptr) return;
    reporters_.push_back(std::make_unique<LogReporter>(*dir_));
    reporters_.push_back(std::make_unique<ProgressReporter>(options.quiet));
  }

  TrainStatus run(RunState s, bool fresh);

  // GenerationContext
  int level() const override { return s_->level; }
  int generation() const override { return gen_; }
  const Evaluation& evaluate(const Contestants& who) override;
  const Evaluation& played(Id id, const std::vector<Outcome>& outcomes) override;
  bool last_of_level() const override {
    return gen_ == c_.generations || budget_spent() || learner_done_;
  }
  bool final() const override {
    return last_of_level() && (s_->level + 1 == c_.levels || budget_spent() || learner_done_);
  }
  void finish_run() override { learner_done_ = true; }
  void report(const Contestants& who) override;
  void forget(const std::vector<Id>& removed) override {
    arena_->after_selection(removed, s_->level, gen_);
  }
  Rng stream(std::uint64_t purpose) const override {
    return Rng::stream(c_.seed, {purpose, static_cast<std::uint64_t>(s_->level),
                                 static_cast<std::uint64_t>(gen_)});
  }

 private:
  bool budget_spent() const { return decisions_spent() || games_spent(); }
  bool decisions_spent() const { return s_->counters.decisions >= c_.decision_budget; }
  bool games_spent() const { return c_.game_budget > 0 && s_->counters.games >= c_.game_budget; }
  void count();  // adds evaluation_ to the run's counters
  bool reporting_point() const;
  void log_generation(const Json& learner_fields);
  void write_summary(const std::string& status) const;
  void note(const std::string& text) const {
    for (const auto& r : reporters_) r->note(text);
  }
  long total_generations() const { return static_cast<long>(c_.levels) * c_.generations; }
  // When the run finishes, level and generation stay at its last generation.
  long done_generations() const {
    return static_cast<long>(s_->level) * c_.generations + s_->generation;
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  TrainConfig c_;
  Json task_keys_;
  std::string hash_;
  TrainOptions opt_;
  std::unique_ptr<Arena> arena_;
  GamePool pool_;
  std::unique_ptr<Learner> learner_;
  const RunDirectory* dir_;
  std::vector<std::unique_ptr<Reporter>> reporters_;  // the log first, then the progress line
  RunState* s_ = nullptr;
  int gen_ = 0;
  Evaluation evaluation_;
  bool learner_done_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double wall_at_start_ = 0.0;
  long done_at_start_ = 0;
};

const Evaluation& Trainer::evaluate(const Contestants& who) {
  evaluation_ = arena_->evaluate(who, s_->level, gen_, pool_);
  count();
  if (arena_->solved()) learner_done_ = true;  // this generation reports and ends the run
  return evaluation_;
}

void Trainer::count() {
  s_->counters.games += evaluation_.games;
  s_->counters.decisions += evaluation_.decisions;
  s_->counters.simulated_s += evaluation_.simulated_s;
}

const Evaluation& Trainer::played(Id id, const std::vector<Outcome>& outcomes) {
  evaluation_ = Evaluation{};
  double sum = 0.0;
  for (const Outcome& o : outcomes) {
    evaluation_.count(o);
    sum += o.reward;
  }
  evaluation_.score[id] = evaluation_.selection[id] =
      outcomes.empty() ? 0.0 : sum / static_cast<double>(outcomes.size());
  count();
  return evaluation_;
}

bool Trainer::reporting_point() const { return last_of_level() || arena_->reports_at(gen_); }

void Trainer::report(const Contestants& who) {
  if (!reporting_point()) return;
  const int level = s_->level;
  Champion champ = arena_->champion(who, level, gen_, evaluation_, pool_);
  champ.report["phase"] = level + 1;
  champ.report["generation"] = gen_;
  champ.report["file"] = "champions/" + RunDirectory::champion_name(level, gen_);
  const Id id = who.id(champ.index);
  // The task's keys let `testbed eval` replay the policy on the task it was trained on.
  const Json training{{"seed", c_.seed},    {"config_hash", hash_}, {"phase", level + 1},
                      {"generation", gen_}, {"host", id},           {"task_config", task_keys_}};
  if (dir_) learner_->save_policy(id, dir_->champion_file(level, gen_), training);
  note(arena_->champion_line(champ.report, id, level, gen_));
  if (final()) {
    for (const std::string& line : arena_->measure_final(champ, who, opt_.cluster)) note(line);
    champ.report["final"] = true;
    if (dir_) learner_->save_policy(id, dir_->final_champion_file(), training);
  }
  s_->reports.push_back(champ.report);
}

void Trainer::log_generation(const Json& learner_fields) {
  const Evaluation& e = evaluation_;
  std::vector<double> scores;
  for (const auto& [id, f] : e.score) scores.push_back(f);
  double best_sel = -std::numeric_limits<double>::infinity(), mean = 0.0;
  for (const auto& [id, f] : e.selection) best_sel = std::max(best_sel, f);
  for (double x : scores) mean += x / static_cast<double>(scores.size());
  const double best = *std::max_element(scores.begin(), scores.end());
  Json line{{"phase", s_->level + 1},
            {"generation", gen_},
            {"best", best},
            {"mean", mean},
            {"median", median(scores)},
            {"best_selection_fitness", best_sel},
            {"hosts", e.score.size()},
            {"games", s_->counters.games},
            {"decisions", s_->counters.decisions},
            {"sim_hours", s_->counters.simulated_s / 3600.0},
            {"wall_s", s_->counters.wall_s}};
  line.update(learner_fields);
  const GenerationRecord record{line,
                                s_->level + 1,
                                gen_,
                                c_.generations,
                                best,
                                mean,
                                s_->counters.simulated_s / 3600.0,
                                arena_->score_unit(),
                                done_generations(),
                                total_generations(),
                                done_at_start_,
                                elapsed()};
  for (const auto& r : reporters_) r->generation(record);
}

void Trainer::write_summary(const std::string& status) const {
  if (!dir_) return;
  const RunState& s = *s_;
  const double wall = s.counters.wall_s;
  Json final_champion;
  for (const Json& r : s.reports)
    if (r.contains("final")) final_champion = r;
  Json summary{{"format", "testbed-run-summary"},
               {"version", 1},
               {"status", status},
               {"task", std::string(c_.task->name)},
               {"task_id", std::string(c_.task->id)},
               {"algorithm", std::string(c_.learner->name)},
               {"seed", c_.seed},
               {"config_hash", hash_},
               {"levels", c_.levels},
               {"generations_per_level", c_.generations},
               {"generations_done", done_generations()},
               {"games", s.counters.games},
               {"decisions", s.counters.decisions},
               {"decision_budget", c_.decision_budget},
               {"sim_hours", s.counters.simulated_s / 3600.0},
               {"wall_s", wall},
               {"games_per_s", wall > 0 ? static_cast<double>(s.counters.games) / wall : 0.0},
               {"x_realtime", wall > 0 ? s.counters.simulated_s / wall : 0.0},
               {"threads", opt_.threads},
               {"mpi_ranks", opt_.cluster ? opt_.cluster->size() : 1},
               {"reports", s.reports},
               {"final_champion", final_champion},
               {"provenance", provenance()},
               {"libraries", library_versions()}};
  if (c_.game_budget > 0) summary["game_budget"] = c_.game_budget;
  summary.update(arena_->summary_fields());
  dir_->write_summary(summary);
}

TrainStatus Trainer::run(RunState s, bool fresh) {
  s_ = &s;
  const std::string checkpoint = (opt_.dir / "checkpoint.json").string();
  if (fresh) {
    arena_->start_level(0);
    learner_->start();
  } else {
    arena_->load(s.arena, checkpoint);
    learner_->load(s.learner, checkpoint);
  }
  wall_at_start_ = s.counters.wall_s;
  done_at_start_ = done_generations();
  long this_invocation = 0;
  while (!s.finished) {
    gen_ = s.generation + 1;
    const Json fields = learner_->generation(*this);
    const bool last = last_of_level(), end = final();
    s.generation = gen_;
    s.counters.wall_s = wall_at_start_ + elapsed();
    log_generation(fields);
    if (end) {
      s.finished = true;
      if (decisions_spent())
        note("decision budget of " + std::to_string(c_.decision_budget) + " spent");
      else if (games_spent())
        note("game budget of " + std::to_string(c_.game_budget) + " spent");
    } else if (last) {
      learner_->next_level();
      ++s.level;
      s.generation = 0;
      arena_->start_level(s.level);
    }
    ++this_invocation;
    bool stop = !s.finished && ((opt_.interrupt && opt_.interrupt->load()) ||
                                (opt_.stop_after > 0 && this_invocation >= opt_.stop_after));
    // Rank 0's signal decides for every rank, so all stop after the same generation.
    if (opt_.cluster) stop = opt_.cluster->broadcast(stop ? "stop" : "go") == "stop";
    if (dir_ &&
        (s.finished || stop || s.generation % c_.checkpoint_every == 0 || s.generation == 0)) {
      s.arena = arena_->save();
      s.learner = learner_->save();
      dir_->save_checkpoint(s, hash_);
    }
    if (stop) {
      write_summary("stopped");
      note("stopped after phase " + std::to_string(s.level + 1) + " generation " +
           std::to_string(s.generation) + "; continue with: testbed train --resume " +
           opt_.dir.string());
      return TrainStatus::stopped;
    }
  }
  write_summary("finished");
  return TrainStatus::finished;
}

// What rank 0 sends the other ranks of an MPI job before a run: its config and, for a
// resumed run, the checkpoint it continues from.
void send_start(const TrainOptions& options, const std::string& config_toml,
                const Json& checkpoint) {
  if (options.cluster == nullptr) return;
  options.cluster->broadcast(Json{{"config", config_toml}, {"checkpoint", checkpoint}}.dump());
}

}  // namespace

TrainStatus train_new(const std::string& config_toml, const TrainOptions& options) {
  const fs::path dir = RunDirectory::normalised(options.dir);
  RunDirectory::check_absent(dir);  // first: a taken directory is the message, whatever the config
  ParsedConfig config = parse_config(config_toml, (dir / "config.toml").string());
  const RunDirectory run_dir = RunDirectory::create(dir, config_toml);
  send_start(options, config_toml, nullptr);
  Trainer trainer(std::move(config), content_hash(config_toml), options, &run_dir);
  return trainer.run(RunState{}, true);
}

TrainStatus train_resume(const TrainOptions& options) {
  const RunDirectory dir = RunDirectory::open(options.dir);
  const std::string text = read_file(dir.config_file());
  ParsedConfig config = parse_config(text, dir.config_file().string());
  const std::string hash = content_hash(text);
  const long generations = config.train.generations;
  const fs::path checkpoint = dir.checkpoint_file();
  if (!fs::exists(checkpoint)) {
    // Stopped before its first checkpoint: nothing of it is kept; it starts again from
    // its config, which gives the run it would have been.
    dir.trim_log(0);
    dir.clear_champions();
    send_start(options, text, nullptr);
    Trainer trainer(std::move(config), hash, options, &dir);
    return trainer.run(RunState{}, true);
  }
  const Json checkpoint_doc = read_json_file(checkpoint);
  RunState s = checkpoint_state(checkpoint_doc, checkpoint.string(), hash);
  if (s.level >= config.train.levels || s.generation > generations)
    throw FileError(checkpoint.string() + ": level " + std::to_string(s.level + 1) +
                    ", generation " + std::to_string(s.generation) +
                    " lies past the run's train.levels = " + std::to_string(config.train.levels) +
                    " x train.generations = " + std::to_string(generations));
  if (s.finished && RunDirectory::finished(dir.path()))
    throw UserError(options.dir.string() + ": the run has already finished");
  // A finished checkpoint without a finished summary: the run was stopped between writing
  // the two. Loading it and running no generation writes the summary it lacks.
  dir.trim_log(static_cast<long>(s.level) * generations + s.generation);
  send_start(options, text, checkpoint_doc);
  Trainer trainer(std::move(config), hash, options, &dir);
  return trainer.run(std::move(s), false);
}

TrainStatus train_worker(const TrainOptions& options) {
  const Json start = Json::parse(options.cluster->broadcast(""));
  const std::string text = start["config"].get<std::string>();
  const std::string source = "config from MPI rank 0";
  ParsedConfig config = parse_config(text, source);
  const std::string hash = content_hash(text);
  const Json& checkpoint = start["checkpoint"];
  Trainer trainer(std::move(config), hash, options, nullptr);
  if (checkpoint.is_null()) return trainer.run(RunState{}, true);
  return trainer.run(checkpoint_state(checkpoint, "checkpoint from MPI rank 0", hash), false);
}

}  // namespace testbed::run
