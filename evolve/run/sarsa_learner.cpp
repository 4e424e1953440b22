#include "evolve/run/sarsa_learner.hpp"

#include <stdexcept>

#include "evolve/policy_file.hpp"
#include "evolve/rollout.hpp"

namespace testbed::run {

namespace {

constexpr Id kLearnerId = 1;  // the one contestant

class FrozenValueFunction final : public Contestants {
 public:
  explicit FrozenValueFunction(const sarsa::Model& m) : model_(m) {}
  std::size_t size() const override { return 1; }
  std::uint64_t id(std::size_t) const override { return kLearnerId; }
  std::unique_ptr<Policy> policy(std::size_t, std::vector<std::uint64_t>*) const override { return sarsa::frozen_policy(model_); }

 private:
  const sarsa::Model& model_;
};

}  // namespace

SarsaLearner::SarsaLearner(const sarsa::Params& params, std::vector<double> widths, int agents, int episodes_per_generation,
                           const Task& task, std::uint64_t)
    : episodes_(episodes_per_generation), task_(task), episode_(task.make_episode()) {
  model_.params = params;
  model_.num_actions = task.num_actions();
  model_.num_agents = agents;
  model_.coder = std::make_shared<const sarsa::TileCoder>(std::move(widths), params.tilings, params.memory_bits);
}

Json SarsaLearner::generation(GenerationContext& ctx) {
  sarsa::SarsaAgents learners(model_.params, *model_.coder, model_.num_actions, model_.num_agents, model_.values, true);
  std::vector<Outcome> outcomes;
  for (int e = 0; e < episodes_; ++e) {
    Rng stream = ctx.stream(kTrainGameStream);
    const std::uint64_t key = stream_key(stream.next(), {static_cast<std::uint64_t>(e)});
    learners.set_stream(Rng::stream(key, {1}));
    outcomes.push_back(rollout(*episode_, learners, {}, Rng(key)));
  }
  const Evaluation& eval = ctx.played(kLearnerId, outcomes);
  (void)eval;
  ctx.report(FrozenValueFunction(model_));
  ctx.forget({});
  long nonzero = 0;
  for (const auto& w : model_.values.weights)
    for (double x : w) nonzero += x != 0.0;
  return Json{{"episodes", episodes_}, {"nonzero_weights", nonzero}};
}

void SarsaLearner::next_level() { throw std::logic_error("Sarsa has one level"); }

void SarsaLearner::save_policy(Id, const std::filesystem::path& file, const Json& training) const {
  write_policy_file(file, model_, task_.name(), task_.observation_size(), task_.num_actions(), training);
}

Json SarsaLearner::save() const { return Json{{"model", sarsa::model_to_json(model_)}}; }

void SarsaLearner::load(const Json& state, std::string_view source) {
  model_ = sarsa::model_from_json(json_field(state, "model", source, "learner: "), task_.observation_size(),
                                  task_.num_actions(), source, "learner model: ");
}

}  // namespace testbed::run
