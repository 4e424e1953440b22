#include "evolve/sbb/sbb_learner.hpp"

#include <limits>

#include "evolve/play/policy_file.hpp"
#include "evolve/play/random_policy.hpp"
#include "evolve/play/rollout.hpp"
#include "evolve/sbb/policy_model.hpp"
#include "evolve/sbb/population_json.hpp"
#include "evolve/sbb/sbb_stored_policy.hpp"
#include "evolve/sbb/selection.hpp"
#include "evolve/sbb/variation.hpp"

namespace testbed::run {

namespace {

// States taken into the bid-profile archive from each generation's games.
constexpr int kArchiveSamplesPerGeneration = 10;
// Random-policy episodes whose states seed the archive (specs/sbb.md 2.8, our decision).
constexpr int kArchiveSeedEpisodes = 5;
constexpr long kMaxId = std::numeric_limits<long>::max();

// The hosts of one level, bidding; ids are host ids.
class Teams final : public Contestants {
 public:
  Teams(const sbb::Population& pop, int level, std::span<const std::vector<sbb::Team>> libraries)
      : teams_(sbb::compile(pop)),
        level_(level),
        libraries_(libraries.first(static_cast<std::size_t>(level))) {}
  std::size_t size() const override { return teams_.size(); }
  std::uint64_t id(std::size_t i) const override { return teams_[i].host_id; }
  std::unique_ptr<Policy> policy(std::size_t i, std::vector<std::uint64_t>* notes) const override {
    auto p = std::make_unique<sbb::SbbPolicy>(teams_[i], level_, libraries_);
    p->record_winners(notes);
    return p;
  }

 private:
  std::vector<sbb::Team> teams_;
  int level_;
  std::span<const std::vector<sbb::Team>> libraries_;
};

}  // namespace

SbbLearner::SbbLearner(const sbb::Params& params, const Task& task, std::uint64_t seed)
    : params_(params), task_(task), seed_(seed), archive_(params.profile_points) {}

void SbbLearner::start() {
  auto episode = task_.make_episode();
  for (int e = 0; e < kArchiveSeedEpisodes; ++e) {
    UniformRandomPolicy policy(
        task_.num_actions(),
        Rng::stream(seed_, {kSeedStatesStream, static_cast<std::uint64_t>(e), 1}));
    rollout(*episode, policy, {},
            Rng::stream(seed_, {kSeedStatesStream, static_cast<std::uint64_t>(e)}),
            [&](const Episode& ep) { archive_.add(ep.observation()); });
  }
}

void SbbLearner::compile_libraries() {
  compiled_.clear();
  for (const sbb::Population& lib : libraries_) compiled_.push_back(sbb::compile(lib));
}

void SbbLearner::sample_archive(const Evaluation& e, const GenerationContext& ctx) {
  if (e.states.empty()) return;
  Rng rng = ctx.stream(kArchiveStream);
  for (int k = 0; k < kArchiveSamplesPerGeneration; ++k)
    archive_.add(e.states[rng.below(e.states.size())]);
}

Json SbbLearner::generation(GenerationContext& ctx) {
  const int gen = ctx.generation();
  Rng rng = ctx.stream(kBreedStream);
  sbb::Breeder breeder(params_, task_.observation_size(), ids_, archive_);
  if (gen == 1) {
    population_ = sbb::Population{};
    population_.level = level_;
    population_.num_actions =
        level_ == 0 ? task_.num_actions() : static_cast<int>(libraries_.back().hosts.size());
    breeder.initialise(population_, gen, rng);
  } else {
    breeder.breed(population_, gen, rng);
  }
  const Evaluation& e = ctx.evaluate(Teams(population_, level_, compiled_));
  for (sbb::Host& h : population_.hosts)
    if (auto it = e.notes.find(h.id); it != e.notes.end())
      h.active.insert(it->second.begin(), it->second.end());
  sample_archive(e, ctx);
  const std::vector<sbb::Id> removed = sbb::select(population_, e.selection, params_.gap);
  ctx.report(Teams(population_, level_, compiled_));
  ctx.forget(removed);
  const int pruned = params_.prune_inactive ? sbb::prune_inactive(population_) : 0;
  population_.collect_garbage();
  population_.check_invariants();

  double team = 0.0, length = 0.0, effective = 0.0;
  for (const sbb::Host& h : population_.hosts) team += static_cast<double>(h.members.size());
  for (const auto& [id, sym] : population_.symbionts) {
    length += static_cast<double>(sym.program.code().size());
    effective += sym.program.effective_size();
  }
  const double symbionts = static_cast<double>(population_.symbionts.size());
  const sbb::VariationStats& v = breeder.stats();
  return Json{{"survivors", population_.hosts.size()},
              {"symbionts", population_.symbionts.size()},
              {"mean_team_size", team / static_cast<double>(population_.hosts.size())},
              {"mean_program_length", length / symbionts},
              {"mean_effective_length", effective / symbionts},
              {"clones", v.clones},
              {"profile_retries", v.profile_retries},
              {"profile_give_ups", v.profile_give_ups},
              {"action_guard_skips", v.action_guard_skips},
              {"pruned", pruned}};
}

void SbbLearner::next_level() {
  libraries_.push_back(std::move(population_));
  ++level_;
  // Empty until the level's first generation fills it, but already of the new level: a
  // checkpoint written at the boundary must read back as this level's population.
  population_ = sbb::Population{};
  population_.level = level_;
  population_.num_actions = static_cast<int>(libraries_.back().hosts.size());
  compile_libraries();
}

void SbbLearner::save_policy(Id id, const std::filesystem::path& file, const Json& training) const {
  const auto model = std::make_shared<const sbb::PolicyModel>(
      sbb::PolicyModel::extract(population_, id, libraries_));
  write_policy_file(file, *sbb::stored_policy(model), task_.name(), task_.observation_size(),
                    task_.num_actions(), training);
}

Json SbbLearner::save() const {
  Json libraries = Json::array();
  for (const sbb::Population& p : libraries_)
    libraries.push_back(sbb::population_to_json(p, false));
  Json archive = Json::array();
  for (const auto& point : archive_.points()) archive.push_back(point);
  return Json{{"level", level_},
              {"next_host_id", ids_.next_host},
              {"next_symbiont_id", ids_.next_symbiont},
              {"libraries", libraries},
              {"population", sbb::population_to_json(population_, true)},
              {"profile_archive", archive}};
}

void SbbLearner::load(const Json& doc, std::string_view source) {
  const std::string src(source);
  const std::string w = "learner: ";
  level_ =
      static_cast<int>(json_integer(json_field(doc, "level", src, w), src, "learner level", 0, 1));
  ids_.next_host = static_cast<sbb::Id>(
      json_integer(json_field(doc, "next_host_id", src, w), src, "next_host_id", 1, kMaxId));
  ids_.next_symbiont = static_cast<sbb::Id>(json_integer(
      json_field(doc, "next_symbiont_id", src, w), src, "next_symbiont_id", 1, kMaxId));
  const Json& libs = json_field(doc, "libraries", src, w);
  if (!libs.is_array() || static_cast<int>(libs.size()) != level_)
    json_error(src, "learner: 'libraries' must hold one frozen level per level below 'level'");
  libraries_.clear();
  int actions = task_.num_actions();
  const int inputs = task_.observation_size();
  for (std::size_t l = 0; l < libs.size(); ++l) {
    libraries_.push_back(sbb::population_from_json(libs[l], static_cast<int>(l), actions,
                                                   params_.registers, inputs, src,
                                                   "libraries[" + std::to_string(l) + "]: "));
    actions = static_cast<int>(libraries_.back().hosts.size());
    if (actions < 2)
      json_error(src, "libraries[" + std::to_string(l) + "]: a library needs at least 2 hosts");
  }
  population_ = sbb::population_from_json(json_field(doc, "population", src, w), level_, actions,
                                          params_.registers, inputs, src, "population: ");
  for (const sbb::Host& h : population_.hosts)
    if (h.id >= ids_.next_host) json_error(src, "'next_host_id' is not above every host id");
  for (const auto& [id, sym] : population_.symbionts)
    if (id >= ids_.next_symbiont)
      json_error(src, "'next_symbiont_id' is not above every symbiont id");
  archive_ = sbb::ProfileArchive(params_.profile_points);
  const Json& archive = json_field(doc, "profile_archive", src, w);
  if (!archive.is_array()) json_error(src, "'profile_archive' must be an array of states");
  for (const Json& point : archive) {
    if (!point.is_array() || static_cast<int>(point.size()) != inputs)
      json_error(src,
                 "profile_archive: every state must hold " + std::to_string(inputs) + " numbers");
    std::vector<double> v;
    for (const Json& x : point)
      v.push_back(json_number(x, src, "profile_archive value", -1e300, 1e300));
    archive_.add(v);
  }
  compile_libraries();
}

}  // namespace testbed::run
