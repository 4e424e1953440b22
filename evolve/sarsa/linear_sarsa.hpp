#pragma once
// Linear Sarsa(lambda) over hashed tile codings: the keepaway framework's learner ([FW]
// LinearSarsaAgent.cc, specs/keepaway.md section 7) with one-dimensional tilings, and
// Sutton & Barto's acrobot learner with tilings over groups of variables. Q(s, a) is
// the sum of the active weights; updates step alpha / (number of active tiles);
// replacing traces, cut below 0.01; epsilon-greedy with random tie-breaking. Several
// agents (the keepers) learn independently, each with its own weights, or share one set.
// An agent's reward is the change of the task's reward clock between its decisions.
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/rng.hpp"
#include "evolve/play/policy.hpp"

namespace testbed::sarsa {

struct Params {
  double alpha = 0.125;
  double gamma = 1.0;
  double lambda = 0.0;
  double epsilon = 0.01;
  double frozen_epsilon = 0.0;  // exploration of a frozen (evaluated) value function: greedy
  int tilings = 32;             // per variable, for the one-dimensional (keepaway) coder
  int memory_bits = 20;
  bool shared = false;  // one weight set for every agent ("hive mind")

  bool operator==(const Params&) const = default;
};

inline constexpr double kMinimumTrace = 0.01;

// Tilings over groups of state variables: group g covers `vars` with `tilings` tilings
// of the given tile widths; tiling j is displaced by j (1 + 2d) / tilings of a tile in
// its d-th dimension (Sutton's tile coder). Every (group, tiling, tile, action) is
// hashed into the 2^memory_bits weights.
struct TilingGroup {
  std::vector<int> vars;
  int tilings = 1;
  std::vector<double> widths;  // one per var
};

class TileCoder {
 public:
  TileCoder(std::vector<TilingGroup> groups, int memory_bits);
  // One group per variable, each with `tilings` tilings (the keepaway framework).
  static TileCoder one_dimensional(const std::vector<double>& widths, int tilings, int memory_bits);
  // The weight indices active for (state, action): tiles_per_action() of them.
  void tiles(std::span<const double> state, int action, std::uint32_t* out) const;
  std::size_t tiles_per_action() const { return per_action_; }
  const std::vector<TilingGroup>& groups() const { return groups_; }
  int memory_bits() const { return memory_bits_; }
  // The largest variable index any group reads, plus one.
  int inputs() const;

 private:
  std::vector<TilingGroup> groups_;
  int memory_bits_;
  std::uint64_t mask_;
  std::size_t per_action_ = 0;
};

// Weights of every agent group, kept sparse-savable.
struct ValueFunction {
  std::vector<std::vector<double>> weights;  // [group][index]
};

class SarsaAgents final : public Policy {
 public:
  // Learning agents: they update `*learn_into` (zero weights are made if it is empty).
  SarsaAgents(const Params& params, const TileCoder& coder, int num_actions, int num_agents,
              ValueFunction* learn_into);
  // A frozen policy reading `values` (which must outlive it), epsilon-greedy with
  // frozen_epsilon (0: greedy).
  SarsaAgents(const Params& params, const TileCoder& coder, int num_actions, int num_agents,
              const ValueFunction& values);
  std::string name() const override { return learning_ ? "sarsa (learning)" : "sarsa (frozen)"; }
  // The exploration and tie-breaking stream of the next episode.
  void set_stream(Rng rng) { rng_ = rng; }
  void begin_decision(int agent, double clock) override;
  int act(std::span<const double> observation) override;
  void end_episode(double clock) override;
  // Q of the first action of the episode that just ended, and its return (final clock
  // minus the clock at that decision), for the acrobot's convergence test.
  double episode_expected() const { return expected_; }
  double episode_received() const { return received_; }
  // Q of every action at the last decision, as the choice saw them (for `eval --trace`).
  std::span<const double> last_values() const { return q_; }

 private:
  struct Agent {
    bool active = false;  // has acted in this episode
    int last_action = -1;
    double last_clock = 0.0;
    double last_q = 0.0;
    std::unordered_map<std::uint32_t, double> traces;
  };
  std::size_t group_of(int agent) const {
    return params_.shared ? 0 : static_cast<std::size_t>(agent);
  }
  double q(const std::vector<double>& w, int action) const;
  int select(std::span<const double> q);
  void update(Agent& a, std::vector<double>& w, double delta);

  Params params_;
  const TileCoder& coder_;
  int num_actions_;
  const ValueFunction& values_;
  ValueFunction* learn_;  // null when frozen
  bool learning_;
  std::vector<Agent> agents_;
  std::vector<std::uint32_t> tiles_;  // [action][tile] for the current state
  std::vector<double> q_;
  int current_ = 0;
  double clock_ = 0.0;
  bool first_ = true;
  double start_clock_ = 0.0, expected_ = 0.0, received_ = 0.0;
  Rng rng_{0};
};

}  // namespace testbed::sarsa
