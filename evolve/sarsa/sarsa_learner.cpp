#include "evolve/sarsa/sarsa_learner.hpp"

#include <cmath>
#include <limits>

#include "evolve/play/policy_file.hpp"
#include "evolve/play/rollout.hpp"
#include "evolve/sarsa/sarsa_stored_policy.hpp"

namespace testbed::run {

namespace {

constexpr Id kLearnerId = 1;  // the one contestant

class FrozenValueFunction final : public Contestants {
 public:
  explicit FrozenValueFunction(const sarsa::Model& m) : model_(m) {}
  std::size_t size() const override { return 1; }
  std::uint64_t id(std::size_t) const override { return kLearnerId; }
  std::unique_ptr<Policy> policy(std::size_t, std::vector<std::uint64_t>*) const override {
    return sarsa::frozen_policy(model_);
  }

 private:
  const sarsa::Model& model_;
};

}  // namespace

SarsaLearner::SarsaLearner(const sarsa::Params& params, sarsa::TileCoder coder, int agents,
                           int episodes_per_generation, Convergence convergence, Limits limits,
                           const Task& task, std::uint64_t)
    : episodes_(episodes_per_generation),
      convergence_(convergence),
      limits_(limits),
      task_(task),
      episode_(task.make_episode()) {
  model_.params = params;
  model_.num_actions = task.num_actions();
  model_.num_agents = agents;
  model_.coder = std::make_shared<const sarsa::TileCoder>(std::move(coder));
}

Json SarsaLearner::generation(GenerationContext& ctx) {
  sarsa::SarsaAgents learners(model_.params, *model_.coder, model_.num_actions, model_.num_agents,
                              &model_.values);
  std::vector<Outcome> outcomes;
  const std::uint64_t base = ctx.stream(kTrainGameStream).next();
  const auto out_of_time = [&] {
    return limits_.max_hours > 0.0 && simulated_s_ >= 3600.0 * limits_.max_hours;
  };
  for (int e = 0; e < episodes_ && converged_after_ == 0 && !out_of_time(); ++e) {
    const std::uint64_t key = stream_key(base, {static_cast<std::uint64_t>(e)});
    learners.set_stream(Rng::stream(key, {1}));
    outcomes.push_back(rollout(*episode_, learners, {}, Rng(key)));
    simulated_s_ += outcomes.back().simulated_s;
    ++episodes_done_;
    if (convergence_.episodes == 0) continue;
    streak_ =
        std::abs(learners.episode_expected() - learners.episode_received()) < convergence_.tolerance
            ? streak_ + 1
            : 0;
    if (streak_ >= convergence_.episodes) converged_after_ = episodes_done_;
  }
  ctx.played(kLearnerId, outcomes);
  if (converged_after_ > 0 || out_of_time()) ctx.finish_run();
  ctx.report(FrozenValueFunction(model_));
  ctx.forget({});
  long nonzero = 0;
  for (const auto& w : model_.values.weights)
    for (double x : w) nonzero += x != 0.0;
  Json fields{{"episodes", outcomes.size()}, {"nonzero_weights", nonzero}};
  if (convergence_.episodes > 0) {
    fields["converged"] = converged_after_ > 0;
    fields["episodes_to_convergence"] = converged_after_;
    fields["streak"] = streak_;
  }
  return fields;
}

void SarsaLearner::save_policy(Id, const std::filesystem::path& file, const Json& training) const {
  write_policy_file(file, *sarsa::stored_policy(borrowed(model_)), task_.name(),
                    task_.observation_size(), task_.num_actions(), training);
}

Json SarsaLearner::save() const {
  return Json{{"model", sarsa::model_to_json(model_)},
              {"streak", streak_},
              {"episodes_done", episodes_done_},
              {"converged_after", converged_after_},
              {"simulated_s", simulated_s_}};
}

void SarsaLearner::load(const Json& state, std::string_view source) {
  model_ = sarsa::model_from_json(json_field(state, "model", source, "learner: "),
                                  task_.observation_size(), task_.num_actions(), source,
                                  "learner model: ");
  constexpr long kMax = std::numeric_limits<long>::max();
  streak_ = json_integer(json_field(state, "streak", source, "learner: "), source, "learner streak",
                         0, kMax);
  episodes_done_ = json_integer(json_field(state, "episodes_done", source, "learner: "), source,
                                "learner episodes_done", 0, kMax);
  converged_after_ = json_integer(json_field(state, "converged_after", source, "learner: "), source,
                                  "learner converged_after", 0, kMax);
  simulated_s_ = json_number(json_field(state, "simulated_s", source, "learner: "), source,
                             "learner simulated_s", 0, 1e300);
}

}  // namespace testbed::run
