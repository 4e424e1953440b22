#include "sims/doublepole/episode.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/math.hpp"

namespace testbed::doublepole {

std::vector<std::vector<double>> generalisation_starts() {
  constexpr double kDeg = kPi / 180.0;
  const double half[4] = {2.16, 1.35, 3.6 * kDeg, 8.6 * kDeg};
  const double at[5] = {0.05, 0.25, 0.5, 0.75, 0.95};
  std::vector<std::vector<double>> starts;
  for (double a : at)
    for (double b : at)
      for (double c : at)
        for (double d : at)
          starts.push_back({-half[0] + 2 * half[0] * a, -half[1] + 2 * half[1] * b,
                            -half[2] + 2 * half[2] * c, -half[3] + 2 * half[3] * d, 0.0, 0.0});
  return starts;
}

DoublePoleEpisode::DoublePoleEpisode(const Params& params)
    : params_(params), engine_(make_engine(params)) {
  reset(std::span<const double>{}, Rng(0));
}

void DoublePoleEpisode::reset(std::span<const double> start, Rng /*rng: starts are given*/) {
  if (start.empty()) {
    State s;
    s.theta1 = params_.start_angle;
    reset(s);
    return;
  }
  if (start.size() != 6)
    throw std::invalid_argument("double-pole start state needs 6 values, got " +
                                std::to_string(start.size()));
  reset(State{start[0], start[1], start[2], start[3], start[4], start[5]});
}

void DoublePoleEpisode::reset(const State& start) {
  engine_->set(start);
  state_ = engine_->state();
  decisions_ = balanced_ = 0;
  failed_ = false;
  jiggle_.fill(0.0);
  observe();
  if (recording_ != nullptr) {
    DoublePoleTrajectory& t = *recording_;
    t.engine = std::string(engine_name(params_.engine));
    t.velocities = params_.velocities;
    t.pole1_half = params_.model.pole1_half;
    t.pole2_half = params_.model.pole2_half;
    t.track_limit_m = params_.track_limit_m;
    t.failure_angle = params_.failure_angle;
    t.force_n = params_.force_n;
    t.decision_interval_s = params_.decision_interval_s();
    t.frames.clear();
    t.balanced = false;
    t.decisions = 0;
  }
}

void DoublePoleEpisode::step(int action) {
  if (action < 0 || action >= params_.force_levels)
    throw std::out_of_range("double-pole action must be in [0, " +
                            std::to_string(params_.force_levels) + "), got " +
                            std::to_string(action));
  if (done()) throw std::logic_error("double-pole episode stepped after it ended");
  const double force = params_.force_of_action(action);
  record_frame(force);
  for (int i = 0; i < params_.steps_per_decision; ++i) engine_->step(force, params_.step_s);
  state_ = engine_->state();
  jiggle_[static_cast<std::size_t>(decisions_) % jiggle_.size()] =
      std::abs(state_.x) + std::abs(state_.dx) + std::abs(state_.theta1) + std::abs(state_.dtheta1);
  ++decisions_;
  failed_ = params_.outside(state_);
  if (!failed_) ++balanced_;
  observe();
  if (done()) record_frame(0.0);
}

void DoublePoleEpisode::record_frame(double force) {
  if (recording_ == nullptr) return;
  recording_->frames.push_back(
      {decisions_ * params_.decision_interval_s(), state_.x, state_.theta1, state_.theta2, force});
  recording_->balanced = !failed_;
  recording_->decisions = decisions_;
}

double DoublePoleEpisode::damping_fitness() const {
  const double f1 = balanced_ / 1000.0;
  if (decisions_ < static_cast<int>(jiggle_.size())) return 0.1 * f1;
  // A still cart (possible with an odd force_levels, which has a zero push) would divide
  // by zero: the sum is floored at 1e-3.
  const double jiggle = std::max(1e-3, std::accumulate(jiggle_.begin(), jiggle_.end(), 0.0));
  return 0.1 * f1 + 0.9 * 0.75 / jiggle;
}

Outcome DoublePoleEpisode::outcome() const {
  Outcome o;
  o.reward = params_.velocities ? static_cast<double>(balanced_) : damping_fitness();
  o.decisions = decisions_;
  o.simulated_s = decisions_ * params_.decision_interval_s();
  o.success = !failed_ && decisions_ >= params_.max_decisions;
  o.end_cause = failed_ ? "fell" : (o.success ? "balanced" : "running");
  const std::array<double, 6> s = state_.as_array();
  o.terminal_state.assign(s.begin(), s.end());
  return o;
}

void DoublePoleEpisode::observe() {
  const State& s = state_;
  if (params_.velocities)
    observation_ = {s.x / 4.8,       s.dx / 2.0,      s.theta1 / 0.52,
                    s.dtheta1 / 2.0, s.theta2 / 0.52, s.dtheta2 / 2.0};
  else
    observation_ = {s.x / 4.8, s.theta1 / 0.52, s.theta2 / 0.52, 0.0, 0.0, 0.0};
}

}  // namespace testbed::doublepole
