#include "evolve/run/trainer.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <set>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/json_file.hpp"
#include "core/stats.hpp"
#include "evolve/baseline_policies.hpp"
#include "evolve/policy_file.hpp"
#include "evolve/rollout.hpp"
#include "evolve/run/acrobot_arena.hpp"
#include "evolve/run/keepaway_arena.hpp"
#include "evolve/run/progress.hpp"
#include "evolve/run/protocol.hpp"
#include "evolve/run/run_state.hpp"
#include "evolve/sbb/policy_model.hpp"
#include "evolve/sbb/selection.hpp"
#include "evolve/sbb/variation.hpp"
#include "sims/library_versions.hpp"

namespace testbed::run {

namespace fs = std::filesystem;

namespace {

// States taken into the bid-profile archive from each generation's games.
constexpr int kArchiveSamplesPerGeneration = 10;
// Random-policy episodes whose states seed the archive (specs/sbb.md 2.8, our decision).
constexpr int kArchiveSeedEpisodes = 5;

struct ParsedConfig {
  TrainConfig train;
  Json task_keys;  // the task's own keys (keepaway.* or acrobot.*) and their values
};

ParsedConfig parse_config(const std::string& text, const std::string& source) {
  const Config config = Config::parse(text, source);
  ConfigReader reader(config);
  ParsedConfig p{read_train_config(reader), Json::object()};
  reader.finish();
  const std::string prefix = std::string(task_name(p.train.task)) + ".";
  for (const auto& [key, value] : reader.resolved())
    if (key.starts_with(prefix)) std::visit([&](const auto& v) { p.task_keys[key] = v; }, value);
  return p;
}

std::unique_ptr<Arena> make_arena(const TrainConfig& c, int threads) {
  if (c.task == TaskKind::keepaway) return std::make_unique<KeepawayArena>(c.keepaway, c.keepaway_fitness, c.seed, threads);
  return std::make_unique<AcrobotArena>(c.acrobot, c.acrobot_fitness, c.seed);
}

std::string champion_name(int level, int generation) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "phase%d-gen%04d.json", level + 1, generation);
  return buf;
}

class Trainer {
 public:
  Trainer(ParsedConfig config, std::string config_hash, const TrainOptions& options)
      : c_(std::move(config.train)),
        task_keys_(std::move(config.task_keys)),
        hash_(std::move(config_hash)),
        opt_(options),
        arena_(make_arena(c_, options.threads)),
        pool_(arena_->task(), options.threads),
        progress_(stdout, options.quiet) {}

  TrainStatus run(RunState s, bool fresh);
  int inputs() const { return arena_->task().observation_size(); }
  int actions() const { return arena_->task().num_actions(); }

 private:
  void seed_archive(RunState& s);
  void compile_libraries(const RunState& s);
  void sample_archive(RunState& s, const Evaluation& e, int generation);
  bool reporting_point(int generation, bool last) const;
  void report(RunState& s, int generation, const Evaluation& e, bool final);
  void log_generation(const RunState& s, int generation, const Evaluation& e, const sbb::VariationStats& v, int pruned);
  void save_champion(const RunState& s, sbb::Id host, const fs::path& file, int generation) const;
  void write_summary(const RunState& s, const std::string& status) const;
  long total_generations() const { return static_cast<long>(c_.levels) * c_.generations; }
  // When the run finishes, level and generation stay at its last generation.
  long done_generations(const RunState& s) const { return static_cast<long>(s.level) * c_.generations + s.generation; }

  TrainConfig c_;
  Json task_keys_;
  std::string hash_;
  TrainOptions opt_;
  std::unique_ptr<Arena> arena_;
  GamePool pool_;
  Progress progress_;
  std::vector<std::vector<sbb::Team>> libraries_;  // compiled RunState::libraries
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double wall_at_start_ = 0.0;
  long done_at_start_ = 0;
};

void Trainer::seed_archive(RunState& s) {
  auto episode = arena_->task().make_episode();
  for (int e = 0; e < kArchiveSeedEpisodes; ++e) {
    UniformRandomPolicy policy(actions(), Rng::stream(c_.seed, {kSeedStatesStream, static_cast<std::uint64_t>(e), 1}));
    rollout(*episode, policy, {}, Rng::stream(c_.seed, {kSeedStatesStream, static_cast<std::uint64_t>(e)}),
            [&](const Episode& ep) { s.archive.add(ep.observation()); });
  }
}

void Trainer::compile_libraries(const RunState& s) {
  libraries_.clear();
  for (const sbb::Population& lib : s.libraries) libraries_.push_back(sbb::compile(lib));
}

void Trainer::sample_archive(RunState& s, const Evaluation& e, int generation) {
  if (e.states.empty()) return;
  Rng rng = Rng::stream(c_.seed, {kArchiveStream, static_cast<std::uint64_t>(s.level), static_cast<std::uint64_t>(generation)});
  for (int k = 0; k < kArchiveSamplesPerGeneration; ++k) s.archive.add(e.states[rng.below(e.states.size())]);
}

bool Trainer::reporting_point(int generation, bool last) const {
  if (last) return true;
  if (c_.task != TaskKind::keepaway) return false;
  for (double g : c_.protocol.report_at)
    if (static_cast<int>(g) == generation) return true;
  return false;
}

void Trainer::save_champion(const RunState& s, sbb::Id host, const fs::path& file, int generation) const {
  const sbb::PolicyModel model = sbb::PolicyModel::extract(s.population, host, s.libraries);
  // The task's keys let `testbed eval` replay the policy on the task it was trained on.
  const Json training{{"seed", c_.seed}, {"config_hash", hash_}, {"phase", s.level + 1}, {"generation", generation},
                      {"host", host}, {"task_config", task_keys_}};
  write_policy_file(file, model, std::string(task_name(c_.task)), inputs(), actions(), training);
}

void Trainer::report(RunState& s, int generation, const Evaluation& e, bool final) {
  const std::vector<sbb::Team> teams = sbb::compile(s.population);
  Champion champ = c_.task == TaskKind::keepaway
                       ? keepaway_champion(teams, libraries_, s.level, generation, c_.seed, c_.protocol, pool_)
                       : acrobot_champion(teams, libraries_, s.level, static_cast<const AcrobotArena&>(*arena_), e.score, pool_);
  champ.report["generation"] = generation;
  const std::string name = champion_name(s.level, generation);
  champ.report["file"] = "champions/" + name;
  save_champion(s, champ.host, opt_.dir / "champions" / name, generation);
  char buf[256];
  if (c_.task == TaskKind::keepaway) {
    const Json& t = champ.report["test"];
    std::snprintf(buf, sizeof buf, "phase %d gen %d champion: host %llu, %d-game mean %.2f s; %d test games %.2f +- %.2f s",
                  s.level + 1, generation, static_cast<unsigned long long>(champ.host), c_.protocol.host_games,
                  champ.report["host_games_mean_s"].get<double>(), c_.protocol.test_games, t["mean"].get<double>(),
                  t["stderr"].get<double>());
  } else {
    std::snprintf(buf, sizeof buf, "level %d champion: host %llu solves %.0f %% of training points; hanging %s in %lld decisions; %.0f %% of generalisation starts",
                  s.level, static_cast<unsigned long long>(champ.host), 100 * champ.report["training_points_solved"].get<double>(),
                  champ.report["hanging_solved"].get<bool>() ? "solved" : "not solved",
                  static_cast<long long>(champ.report["hanging_decisions"].get<std::int64_t>()),
                  100 * champ.report["generalisation_solved"].get<double>());
  }
  progress_.line(buf);
  if (final) {
    if (c_.task == TaskKind::keepaway && !c_.protocol.other_fields.empty()) {
      const sbb::Team& team = *std::find_if(teams.begin(), teams.end(), [&](const sbb::Team& t) { return t.host_id == champ.host; });
      champ.report["other_fields"] =
          keepaway_other_fields(team, libraries_, s.level, c_.seed, c_.keepaway, c_.protocol, opt_.threads);
      for (const Json& f : champ.report["other_fields"]) {
        std::snprintf(buf, sizeof buf, "  final champion on %g m field: %.2f +- %.2f s", f["field_m"].get<double>(),
                      f["mean"].get<double>(), f["stderr"].get<double>());
        progress_.line(buf);
      }
    }
    champ.report["final"] = true;
    save_champion(s, champ.host, opt_.dir / "champion.json", generation);
  }
  s.reports.push_back(champ.report);
}

void Trainer::log_generation(const RunState& s, int generation, const Evaluation& e, const sbb::VariationStats& v, int pruned) {
  std::vector<double> scores;
  for (const auto& [id, f] : e.score) scores.push_back(f);
  double best_sel = -std::numeric_limits<double>::infinity(), mean = 0.0;
  for (const auto& [id, f] : e.selection) best_sel = std::max(best_sel, f);
  for (double x : scores) mean += x / static_cast<double>(scores.size());
  double team = 0.0, length = 0.0, effective = 0.0;
  for (const sbb::Host& h : s.population.hosts) team += static_cast<double>(h.members.size());
  for (const auto& [id, sym] : s.population.symbionts) {
    length += static_cast<double>(sym.program.code().size());
    effective += sym.program.effective_size();
  }
  const double hosts = static_cast<double>(s.population.hosts.size());
  const double symbionts = static_cast<double>(s.population.symbionts.size());
  const double best = *std::max_element(scores.begin(), scores.end());
  const Json line{{"phase", s.level + 1},
                  {"generation", generation},
                  {"best", best},
                  {"mean", mean},
                  {"median", median(scores)},
                  {"best_selection_fitness", best_sel},
                  {"hosts", e.score.size()},
                  {"survivors", s.population.hosts.size()},
                  {"symbionts", s.population.symbionts.size()},
                  {"mean_team_size", team / hosts},
                  {"mean_program_length", length / symbionts},
                  {"mean_effective_length", effective / symbionts},
                  {"games", s.counters.games},
                  {"decisions", s.counters.decisions},
                  {"sim_hours", s.counters.simulated_s / 3600.0},
                  {"wall_s", s.counters.wall_s},
                  {"clones", v.clones},
                  {"profile_retries", v.profile_retries},
                  {"profile_give_ups", v.profile_give_ups},
                  {"action_guard_skips", v.action_guard_skips},
                  {"pruned", pruned}};
  std::ofstream out(opt_.dir / "generations.jsonl", std::ios::app);
  out << line.dump() << "\n";
  if (!out) throw FileError((opt_.dir / "generations.jsonl").string() + ": cannot append");
  char buf[200];
  const char* unit = c_.task == TaskKind::keepaway ? " s" : "";
  std::snprintf(buf, sizeof buf, "phase %d gen %d/%d: best %.2f%s, mean %.2f%s, %zu symbionts, %.1f sim h", s.level + 1,
                generation, c_.generations, best, unit, mean, unit, s.population.symbionts.size(),
                s.counters.simulated_s / 3600.0);
  progress_.generation(buf, done_generations(s), total_generations(),
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(), done_at_start_);
}

void Trainer::write_summary(const RunState& s, const std::string& status) const {
  const double wall = s.counters.wall_s;
  Json final_champion;
  for (const Json& r : s.reports)
    if (r.contains("final")) final_champion = r;
  write_json_file(opt_.dir / "summary.json",
                  Json{{"format", "testbed-run-summary"},
                       {"version", 1},
                       {"status", status},
                       {"task", task_name(c_.task)},
                       {"seed", c_.seed},
                       {"config_hash", hash_},
                       {"levels", c_.levels},
                       {"generations_per_level", c_.generations},
                       {"generations_done", done_generations(s)},
                       {"games", s.counters.games},
                       {"decisions", s.counters.decisions},
                       {"decision_budget", c_.decision_budget},
                       {"sim_hours", s.counters.simulated_s / 3600.0},
                       {"wall_s", wall},
                       {"games_per_s", wall > 0 ? static_cast<double>(s.counters.games) / wall : 0.0},
                       {"x_realtime", wall > 0 ? s.counters.simulated_s / wall : 0.0},
                       {"threads", opt_.threads},
                       {"reports", s.reports},
                       {"final_champion", final_champion},
                       {"provenance", provenance()},
                       {"libraries", library_versions()}});
}

TrainStatus Trainer::run(RunState s, bool fresh) {
  if (fresh) {
    arena_->start_level(0);
    s.archive = sbb::ProfileArchive(c_.sbb.profile_points);
    seed_archive(s);
  } else {
    arena_->load(s.arena, (opt_.dir / "checkpoint.json").string());
  }
  compile_libraries(s);
  wall_at_start_ = s.counters.wall_s;
  done_at_start_ = done_generations(s);
  long this_invocation = 0;
  while (!s.finished) {
    const int gen = s.generation + 1;
    Rng rng = Rng::stream(c_.seed, {kBreedStream, static_cast<std::uint64_t>(s.level), static_cast<std::uint64_t>(gen)});
    sbb::Breeder breeder(c_.sbb, inputs(), s.ids, s.archive);
    if (gen == 1) {
      s.population = sbb::Population{};
      s.population.level = s.level;
      s.population.num_actions = s.level == 0 ? actions() : static_cast<int>(s.libraries.back().hosts.size());
      breeder.initialise(s.population, gen, rng);
    } else {
      breeder.breed(s.population, gen, rng);
    }
    const Evaluation e = arena_->evaluate(s.population, libraries_, s.level, gen, pool_);
    for (sbb::Host& h : s.population.hosts)
      if (auto it = e.winners.find(h.id); it != e.winners.end()) h.active.insert(it->second.begin(), it->second.end());
    sample_archive(s, e, gen);
    s.counters.games += e.games;
    s.counters.decisions += e.decisions;
    s.counters.simulated_s += e.simulated_s;
    const std::vector<sbb::Id> removed = sbb::select(s.population, e.selection, c_.sbb.gap);
    const bool budget_spent = s.counters.decisions >= c_.decision_budget;
    const bool last_of_level = gen == c_.generations || budget_spent;
    const bool final = last_of_level && (s.level + 1 == c_.levels || budget_spent);
    if (reporting_point(gen, last_of_level)) report(s, gen, e, final);
    arena_->after_selection(removed, s.level, gen);
    const int pruned = c_.sbb.prune_inactive ? sbb::prune_inactive(s.population) : 0;
    s.population.collect_garbage();
    s.population.check_invariants();
    s.generation = gen;
    s.counters.wall_s = wall_at_start_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    log_generation(s, gen, e, breeder.stats(), pruned);
    if (final) {
      s.finished = true;
      if (budget_spent) progress_.line("decision budget of " + std::to_string(c_.decision_budget) + " spent");
    } else if (last_of_level) {
      s.libraries.push_back(std::move(s.population));
      s.population = sbb::Population{};
      ++s.level;
      s.generation = 0;
      arena_->start_level(s.level);
      compile_libraries(s);
    }
    ++this_invocation;
    const bool stop = !s.finished && ((opt_.interrupt && opt_.interrupt->load()) ||
                                      (opt_.stop_after > 0 && this_invocation >= opt_.stop_after));
    if (s.finished || stop || s.generation % c_.checkpoint_every == 0 || s.generation == 0) {
      s.arena = arena_->save();
      save_checkpoint(opt_.dir / "checkpoint.json", s, hash_);
    }
    if (stop) {
      write_summary(s, "stopped");
      progress_.line("stopped after phase " + std::to_string(s.level + 1) + " generation " + std::to_string(s.generation) +
                     "; continue with: testbed train --resume " + opt_.dir.string());
      return TrainStatus::stopped;
    }
  }
  write_summary(s, "finished");
  return TrainStatus::finished;
}

// generations.jsonl keeps only the generations the checkpoint holds (a crash between a
// log line and its checkpoint would otherwise repeat lines on resume).
void trim_generation_log(const fs::path& dir, long keep) {
  const fs::path file = dir / "generations.jsonl";
  if (!fs::exists(file)) return;
  std::ifstream in(file);
  std::string line, kept;
  for (long n = 0; n < keep && std::getline(in, line); ++n) kept += line + "\n";
  write_file_atomic(file, kept);
}

}  // namespace

TrainStatus train_new(const std::string& config_toml, const TrainOptions& options) {
  if (fs::exists(options.dir))
    throw UserError("run directory " + options.dir.string() +
                    " already exists; choose another --out, or continue it with: testbed train --resume " + options.dir.string());
  const fs::path config_file = options.dir / "config.toml";
  ParsedConfig config = parse_config(config_toml, config_file.string());
  std::error_code ec;
  fs::create_directories(options.dir / "champions", ec);
  if (ec) throw FileError(options.dir.string() + ": cannot create the run directory: " + ec.message());
  write_file_atomic(config_file, config_toml);
  Trainer trainer(std::move(config), content_hash(config_toml), options);
  return trainer.run(RunState{}, true);
}

TrainStatus train_resume(const TrainOptions& options) {
  const fs::path config_file = options.dir / "config.toml";
  if (!fs::exists(config_file)) throw FileError(config_file.string() + ": not found; is " + options.dir.string() + " a run directory?");
  const std::string text = read_file(config_file);
  ParsedConfig config = parse_config(text, config_file.string());
  const std::string hash = content_hash(text);
  const sbb::Params sbb = config.train.sbb;
  const long generations = config.train.generations;
  Trainer trainer(std::move(config), hash, options);
  RunState s = load_checkpoint(options.dir / "checkpoint.json", hash, sbb.registers, trainer.inputs(), trainer.actions(),
                               sbb.profile_points);
  if (s.finished) throw UserError(options.dir.string() + ": the run has already finished");
  trim_generation_log(options.dir, static_cast<long>(s.level) * generations + s.generation);
  return trainer.run(std::move(s), false);
}

}  // namespace testbed::run
