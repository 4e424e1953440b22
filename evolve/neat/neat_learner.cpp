#include "evolve/neat/neat_learner.hpp"

#include <algorithm>
#include <stdexcept>

#include "evolve/neat/neat_policy.hpp"
#include "evolve/neat/neat_stored_policy.hpp"
#include "evolve/play/policy_file.hpp"

namespace testbed::run {

namespace {

class Genomes final : public Contestants {
 public:
  Genomes(const std::vector<neat::Organism>& o, const neat::Params& p, int actions)
      : organisms_(o), wiring_(neat::wiring(p, actions)) {}
  std::size_t size() const override { return organisms_.size(); }
  std::uint64_t id(std::size_t i) const override { return organisms_[i].genome.id; }
  std::unique_ptr<Policy> policy(std::size_t i, std::vector<std::uint64_t>*) const override {
    return std::make_unique<neat::NeatPolicy>(organisms_[i].genome, wiring_);
  }

 private:
  const std::vector<neat::Organism>& organisms_;
  neat::Wiring wiring_;
};

}  // namespace

NeatLearner::NeatLearner(const neat::Params& params, const Task& task, std::uint64_t seed)
    : params_(params), task_(task), seed_(seed) {}

int NeatLearner::outputs() const {
  return neat::decoded_size(neat::wiring(params_, 0).decoding, task_.num_actions());
}

int NeatLearner::inputs() const {
  return neat::encoded_size(neat::wiring(params_, 0).encoding, task_.observation_size());
}

void NeatLearner::start() {
  Rng rng = Rng::stream(seed_, {kBreedStream, 0, 0});
  population_ = std::make_unique<neat::Population>(inputs(), outputs(), params_, rng);
}

Json NeatLearner::generation(GenerationContext& ctx) {
  std::vector<neat::Organism>& organisms = population_->organisms();
  const Evaluation& e = ctx.evaluate(Genomes(organisms, params_, task_.num_actions()));
  // NEAT needs fitness >= 0 (spec pitfall 1): keepaway durations and Eq. 2 are.
  for (neat::Organism& o : organisms) o.fitness = std::max(0.0, e.selection.at(o.genome.id));
  evaluated_ = organisms;
  ctx.report(Genomes(evaluated_, params_, task_.num_actions()));
  double nodes = 0, links = 0;
  std::vector<Id> removed;
  for (const neat::Organism& o : evaluated_) {
    nodes += static_cast<double>(o.genome.nodes.size());
    links += static_cast<double>(std::count_if(o.genome.links.begin(), o.genome.links.end(),
                                               [](const neat::LinkGene& l) { return l.enabled; }));
    removed.push_back(o.genome.id);
  }
  const std::size_t species = population_->species().size();
  Rng rng = ctx.stream(kBreedStream);
  population_->epoch(rng);
  ctx.forget(removed);
  const double n = static_cast<double>(evaluated_.size());
  return Json{{"species", species}, {"mean_nodes", nodes / n}, {"mean_enabled_links", links / n}};
}

void NeatLearner::save_policy(Id id, const std::filesystem::path& file,
                              const Json& training) const {
  for (const neat::Organism& o : evaluated_)
    if (o.genome.id == id)
      return write_policy_file(
          file,
          *neat::stored_policy(borrowed(o.genome), neat::wiring(params_, task_.num_actions())),
          task_.name(), task_.observation_size(), task_.num_actions(), training);
  throw std::logic_error("NeatLearner::save_policy: no evaluated genome " + std::to_string(id));
}

Json NeatLearner::save() const { return Json{{"population", population_->to_json()}}; }

void NeatLearner::load(const Json& state, std::string_view source) {
  population_ = std::make_unique<neat::Population>(
      params_, json_field(state, "population", source, "learner: "), inputs(), outputs(), source);
}

}  // namespace testbed::run
