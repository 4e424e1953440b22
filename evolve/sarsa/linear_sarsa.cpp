#include "evolve/sarsa/linear_sarsa.hpp"

#include <cmath>
#include <stdexcept>

namespace testbed::sarsa {

TileCoder::TileCoder(std::vector<double> widths, int tilings, int memory_bits)
    : widths_(std::move(widths)), tilings_(tilings), memory_bits_(memory_bits), mask_((1ull << memory_bits) - 1) {
  for (double w : widths_)
    if (!(w > 0.0)) throw std::invalid_argument("TileCoder: tile widths must be positive");
}

void TileCoder::tiles(std::span<const double> state, int action, std::uint32_t* out) const {
  const auto n = static_cast<std::int64_t>(tilings_);
  for (std::size_t v = 0; v < widths_.size(); ++v) {
    // The tile index in the finest grid; tiling j groups it with the n - 1 cells before
    // it, counting from cell j, so the tilings are offset by one cell each.
    const auto cell = static_cast<std::int64_t>(std::floor(state[v] / widths_[v] * static_cast<double>(n)));
    for (std::int64_t j = 0; j < n; ++j) {
      const std::int64_t offset = ((cell - j) % n + n) % n;
      const std::int64_t tile = cell - offset;
      const std::uint64_t key = stream_key(static_cast<std::uint64_t>(tile),
                                           {static_cast<std::uint64_t>(v), static_cast<std::uint64_t>(j),
                                            static_cast<std::uint64_t>(action)});
      *out++ = static_cast<std::uint32_t>(key & mask_);
    }
  }
}

SarsaAgents::SarsaAgents(const Params& params, const TileCoder& coder, int num_actions, int num_agents, ValueFunction& values,
                         bool learning)
    : params_(params), coder_(coder), num_actions_(num_actions), values_(values), learning_(learning),
      agents_(static_cast<std::size_t>(num_agents)),
      tiles_(static_cast<std::size_t>(num_actions) * coder.tiles_per_action()),
      q_(static_cast<std::size_t>(num_actions)) {
  const std::size_t groups = params.shared ? 1 : static_cast<std::size_t>(num_agents);
  if (values_.weights.empty()) values_.weights.assign(groups, std::vector<double>(std::size_t{1} << params.memory_bits, 0.0));
  if (values_.weights.size() != groups) throw std::invalid_argument("SarsaAgents: weight sets do not match the agents");
}

std::vector<double>& SarsaAgents::weights_of(int agent) {
  return values_.weights[params_.shared ? 0 : static_cast<std::size_t>(agent)];
}

double SarsaAgents::q(const std::vector<double>& w, int action) const {
  const std::size_t n = coder_.tiles_per_action();
  const std::uint32_t* t = &tiles_[static_cast<std::size_t>(action) * n];
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += w[t[i]];
  return sum;
}

int SarsaAgents::select(std::span<const double> q) {
  if (learning_ && rng_.bernoulli(params_.epsilon)) return static_cast<int>(rng_.below(static_cast<std::uint64_t>(num_actions_)));
  int best = 0, ties = 0;
  for (int a = 1; a < num_actions_; ++a) {
    if (q[static_cast<std::size_t>(a)] > q[static_cast<std::size_t>(best)]) {
      best = a;
      ties = 0;
    } else if (q[static_cast<std::size_t>(a)] == q[static_cast<std::size_t>(best)] &&
               rng_.below(static_cast<std::uint64_t>(++ties + 1)) == 0) {
      best = a;  // each tied action equally likely
    }
  }
  return best;
}

void SarsaAgents::update(Agent& a, std::vector<double>& w, double delta) {
  const double step = delta * params_.alpha / static_cast<double>(coder_.tiles_per_action());
  for (const auto& [f, e] : a.traces) w[f] += step * e;
}

void SarsaAgents::begin_decision(int agent, double clock) {
  if (agent < 0 || agent >= static_cast<int>(agents_.size())) throw std::out_of_range("SarsaAgents: no agent " + std::to_string(agent));
  current_ = agent;
  clock_ = clock;
}

int SarsaAgents::act(std::span<const double> obs) {
  Agent& a = agents_[static_cast<std::size_t>(current_)];
  std::vector<double>& w = weights_of(current_);
  const std::size_t n = coder_.tiles_per_action();
  for (int act = 0; act < num_actions_; ++act) coder_.tiles(obs, act, &tiles_[static_cast<std::size_t>(act) * n]);
  for (int act = 0; act < num_actions_; ++act) q_[static_cast<std::size_t>(act)] = q(w, act);
  const int chosen = select(q_);
  if (learning_) {
    if (a.active) {
      // The SMDP step of this agent: reward = clock since its last decision.
      const double delta = (clock_ - a.last_clock) + params_.gamma * q_[static_cast<std::size_t>(chosen)] - a.last_q;
      update(a, w, delta);
      q_[static_cast<std::size_t>(chosen)] = q(w, chosen);
      const double decay = params_.gamma * params_.lambda;
      for (auto it = a.traces.begin(); it != a.traces.end();) {
        it->second *= decay;
        it = it->second < kMinimumTrace ? a.traces.erase(it) : std::next(it);
      }
      // Replacing traces: the other actions' tiles of this state are cleared.
      for (int other = 0; other < num_actions_; ++other)
        if (other != chosen)
          for (std::size_t i = 0; i < n; ++i) a.traces.erase(tiles_[static_cast<std::size_t>(other) * n + i]);
    } else {
      a.traces.clear();
    }
    for (std::size_t i = 0; i < n; ++i) a.traces[tiles_[static_cast<std::size_t>(chosen) * n + i]] = 1.0;
  }
  a.active = true;
  a.last_action = chosen;
  a.last_clock = clock_;
  a.last_q = q_[static_cast<std::size_t>(chosen)];
  return chosen;
}

void SarsaAgents::end_episode(double clock) {
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    Agent& a = agents_[k];
    if (learning_ && a.active) update(a, weights_of(static_cast<int>(k)), (clock - a.last_clock) - a.last_q);
    a = Agent{};
  }
}

}  // namespace testbed::sarsa
