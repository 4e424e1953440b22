#include "evolve/sarsa/sarsa_stored_policy.hpp"

#include <cstdio>

namespace testbed::sarsa {

namespace {

// After each decision: every action's Q and the action taken (greedy unless
// frozen_epsilon explores), in the format of NEAT's trace.
class TracedSarsa final : public Policy {
 public:
  explicit TracedSarsa(std::unique_ptr<SarsaAgents> agents) : agents_(std::move(agents)) {}
  std::string name() const override { return agents_->name(); }
  void begin_decision(int agent, double clock) override { agents_->begin_decision(agent, clock); }
  void end_episode(double clock) override { agents_->end_episode(clock); }
  int act(std::span<const double> observation) override {
    const int a = agents_->act(observation);
    std::printf("  values:");
    for (double q : agents_->last_values()) std::printf(" %.6g", q);
    std::printf("  -> action %d\n", a);
    return a;
  }

 private:
  std::unique_ptr<SarsaAgents> agents_;
};

class StoredSarsa final : public StoredPolicy {
 public:
  explicit StoredSarsa(std::shared_ptr<const Model> m) : model_(std::move(m)) {}
  std::string_view algorithm() const override { return "sarsa"; }
  std::string_view kind() const override { return "a Sarsa value function"; }
  Json to_json() const override { return model_to_json(*model_); }
  // Greedy on its learned Q (the model outlives the policy: this object holds it, and
  // the policy file holds this).
  std::unique_ptr<Policy> make_policy() const override { return frozen_policy(*model_); }
  std::unique_ptr<Policy> make_traced_policy() const override {
    return std::make_unique<TracedSarsa>(frozen_agents(*model_));
  }

  std::string describe() const override {
    const long nonzero = nonzero_weights();
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "  linear Sarsa value function: %zu weight set%s of 2^%d, %ld nonzero; %d "
                  "tilings per variable\n",
                  model_->values.weights.size(), model_->values.weights.size() == 1 ? "" : "s",
                  model_->params.memory_bits, nonzero, model_->params.tilings);
    return buf;
  }
  std::vector<std::pair<std::string, double>> sizes() const override {
    return {{"nonzero-weights", static_cast<double>(nonzero_weights())}};
  }
  long nonzero_weights() const {
    long nonzero = 0;
    for (const auto& w : model_->values.weights)
      for (double x : w) nonzero += x != 0.0;
    return nonzero;
  }
  std::string dot() const override { return ""; }

 private:
  std::shared_ptr<const Model> model_;
};

// The file's model, its errors placed under "policy: ".
Model policy_model(const Json& policy, int inputs, int num_actions, const std::string& source) {
  return model_from_json(policy, inputs, num_actions, source, "policy: ");
}

}  // namespace

std::shared_ptr<const StoredPolicy> stored_policy(std::shared_ptr<const Model> model) {
  return std::make_shared<StoredSarsa>(std::move(model));
}

}  // namespace testbed::sarsa

namespace testbed {
const StoredPolicyFormat kSarsaPolicyFormat{
    "sarsa", read_stored<sarsa::StoredSarsa, sarsa::Model, sarsa::policy_model>};
}  // namespace testbed
