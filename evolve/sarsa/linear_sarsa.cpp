#include "evolve/sarsa/linear_sarsa.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace testbed::sarsa {

TileCoder::TileCoder(std::vector<TilingGroup> groups, int memory_bits)
    : groups_(std::move(groups)), memory_bits_(memory_bits), mask_((1ull << memory_bits) - 1) {
  for (const TilingGroup& g : groups_) {
    if (g.vars.empty() || g.vars.size() > 8 || g.vars.size() != g.widths.size() || g.tilings < 1)
      throw std::invalid_argument(
          "TileCoder: a group needs 1 to 8 variables, one width each, and tilings");
    for (double w : g.widths)
      if (!(w > 0.0)) throw std::invalid_argument("TileCoder: tile widths must be positive");
    per_action_ += static_cast<std::size_t>(g.tilings);
  }
}

TileCoder TileCoder::one_dimensional(const std::vector<double>& widths, int tilings,
                                     int memory_bits) {
  std::vector<TilingGroup> groups;
  for (std::size_t v = 0; v < widths.size(); ++v)
    groups.push_back(TilingGroup{{static_cast<int>(v)}, tilings, {widths[v]}});
  return TileCoder(std::move(groups), memory_bits);
}

int TileCoder::inputs() const {
  int n = 0;
  for (const TilingGroup& g : groups_)
    for (int v : g.vars) n = std::max(n, v + 1);
  return n;
}

void TileCoder::tiles(std::span<const double> state, int action, std::uint32_t* out) const {
  std::int64_t cells[8], tile[8];
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    const TilingGroup& g = groups_[gi];
    const auto n = static_cast<std::int64_t>(g.tilings);
    const std::size_t dims = std::min<std::size_t>(g.vars.size(), 8);
    // Cell indices in the grid n times finer than a tile.
    for (std::size_t d = 0; d < dims; ++d)
      cells[d] = static_cast<std::int64_t>(std::floor(state[static_cast<std::size_t>(g.vars[d])] /
                                                      g.widths[d] * static_cast<double>(n)));
    for (std::int64_t j = 0; j < n; ++j) {
      for (std::size_t d = 0; d < dims; ++d) {
        // The tile of tiling j: the cells grouped n at a time, starting from the cell
        // displaced by j (1 + 2d).
        const std::int64_t base = j * static_cast<std::int64_t>(1 + 2 * d);
        tile[d] = cells[d] - (((cells[d] - base) % n) + n) % n;
      }
      std::uint64_t key = stream_key(static_cast<std::uint64_t>(tile[0]),
                                     {static_cast<std::uint64_t>(gi), static_cast<std::uint64_t>(j),
                                      static_cast<std::uint64_t>(action)});
      for (std::size_t d = 1; d < dims; ++d)
        key = stream_key(key, {static_cast<std::uint64_t>(tile[d])});
      *out++ = static_cast<std::uint32_t>(key & mask_);
    }
  }
}

namespace {
ValueFunction& with_weights(ValueFunction& v, const Params& p, int num_agents) {
  if (v.weights.empty())
    v.weights.assign(p.shared ? 1 : static_cast<std::size_t>(num_agents),
                     std::vector<double>(std::size_t{1} << p.memory_bits, 0.0));
  return v;
}
}  // namespace

SarsaAgents::SarsaAgents(const Params& params, const TileCoder& coder, int num_actions,
                         int num_agents, ValueFunction* learn_into)
    : SarsaAgents(
          params, coder, num_actions, num_agents,
          static_cast<const ValueFunction&>(with_weights(*learn_into, params, num_agents))) {
  learn_ = learn_into;
  learning_ = true;
}

SarsaAgents::SarsaAgents(const Params& params, const TileCoder& coder, int num_actions,
                         int num_agents, const ValueFunction& values)
    : params_(params),
      coder_(coder),
      num_actions_(num_actions),
      values_(values),
      learn_(nullptr),
      learning_(false),
      agents_(static_cast<std::size_t>(num_agents)),
      tiles_(static_cast<std::size_t>(num_actions) * coder.tiles_per_action()),
      q_(static_cast<std::size_t>(num_actions)) {
  const std::size_t groups = params.shared ? 1 : static_cast<std::size_t>(num_agents);
  if (values_.weights.size() != groups)
    throw std::invalid_argument("SarsaAgents: weight sets do not match the agents");
}

double SarsaAgents::q(const std::vector<double>& w, int action) const {
  const std::size_t n = coder_.tiles_per_action();
  const std::uint32_t* t = &tiles_[static_cast<std::size_t>(action) * n];
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += w[t[i]];
  return sum;
}

int SarsaAgents::select(std::span<const double> q) {
  const double epsilon = learning_ ? params_.epsilon : params_.frozen_epsilon;
  if (epsilon > 0.0 && rng_.bernoulli(epsilon))
    return static_cast<int>(rng_.below(static_cast<std::uint64_t>(num_actions_)));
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
  if (agent < 0 || agent >= static_cast<int>(agents_.size()))
    throw std::out_of_range("SarsaAgents: no agent " + std::to_string(agent));
  current_ = agent;
  clock_ = clock;
}

int SarsaAgents::act(std::span<const double> obs) {
  Agent& a = agents_[static_cast<std::size_t>(current_)];
  const std::vector<double>& w = values_.weights[group_of(current_)];
  const std::size_t n = coder_.tiles_per_action();
  for (int act = 0; act < num_actions_; ++act)
    coder_.tiles(obs, act, &tiles_[static_cast<std::size_t>(act) * n]);
  for (int act = 0; act < num_actions_; ++act) q_[static_cast<std::size_t>(act)] = q(w, act);
  const int chosen = select(q_);
  if (learning_) {
    if (a.active) {
      // The SMDP step of this agent: reward = clock since its last decision.
      const double delta =
          (clock_ - a.last_clock) + params_.gamma * q_[static_cast<std::size_t>(chosen)] - a.last_q;
      update(a, learn_->weights[group_of(current_)], delta);
      q_[static_cast<std::size_t>(chosen)] = q(w, chosen);
      const double decay = params_.gamma * params_.lambda;
      for (auto it = a.traces.begin(); it != a.traces.end();) {
        it->second *= decay;
        it = it->second < kMinimumTrace ? a.traces.erase(it) : std::next(it);
      }
      // Replacing traces: the other actions' tiles of this state are cleared.
      for (int other = 0; other < num_actions_; ++other)
        if (other != chosen)
          for (std::size_t i = 0; i < n; ++i)
            a.traces.erase(tiles_[static_cast<std::size_t>(other) * n + i]);
    } else {
      a.traces.clear();
    }
    for (std::size_t i = 0; i < n; ++i)
      a.traces[tiles_[static_cast<std::size_t>(chosen) * n + i]] = 1.0;
  }
  if (first_) {
    first_ = false;
    start_clock_ = clock_;
    expected_ = q_[static_cast<std::size_t>(chosen)];
  }
  a.active = true;
  a.last_action = chosen;
  a.last_clock = clock_;
  a.last_q = q_[static_cast<std::size_t>(chosen)];
  return chosen;
}

void SarsaAgents::end_episode(double clock) {
  received_ = clock - start_clock_;
  first_ = true;
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    Agent& a = agents_[k];
    if (learning_ && a.active)
      update(a, learn_->weights[group_of(static_cast<int>(k))], (clock - a.last_clock) - a.last_q);
    a = Agent{};
  }
}

}  // namespace testbed::sarsa
