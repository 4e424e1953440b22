#include "sims/acrobot/episode.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "sims/acrobot/dynamics.hpp"

namespace testbed::acrobot {

AcrobotEpisode::AcrobotEpisode(const Params& params)
    : params_(params), engine_(make_engine(params)) {
  reset(State{});
}

void AcrobotEpisode::reset(std::span<const double> start, Rng /*rng: starts are given*/) {
  if (start.empty()) {
    reset(State{});
    return;
  }
  if (start.size() != 4) {
    throw std::invalid_argument("acrobot start state needs 4 values, got " +
                                std::to_string(start.size()));
  }
  const State s{start[0], start[1], start[2], start[3]};
  check_start(s, params_.model, "acrobot");
  reset(s);
}

void AcrobotEpisode::reset(const State& start) {
  engine_->set_state(start);
  state_ = engine_->state();
  decisions_ = 0;
  // The goal is tested only after a decision (as Gymnasium does and as seed 001 counts
  // interactions), so a start already above the line still takes one decision.
  reached_ = false;
  max_height_ = tip_height(params_.model, state_);
  observe();
  if (recording_ != nullptr) {
    begin_recording(*recording_, params_.case_id, std::string(engine_name(params_.engine)),
                    params_.model, params_.decision_interval_s);
  }
}

void AcrobotEpisode::step(int action) {
  if (action < 0 || action >= kNumActions) {
    throw std::out_of_range("acrobot action must be 0, 1 or 2, got " + std::to_string(action));
  }
  if (done()) throw std::logic_error("acrobot episode stepped after it ended");
  const double torque = torque_of_action(action);
  record_frame(torque);
  double height = 0.0;
  for (int i = 0; i < params_.steps_per_decision; ++i) {
    engine_->step(torque);
    state_ = engine_->state();
    height = tip_height(params_.model, state_);
    if (height > max_height_) max_height_ = height;
  }
  ++decisions_;
  reached_ = height > params_.model.l1;  // goal_reached(), without recomputing the height
  observe();
  if (done()) record_frame(0.0);
}

Outcome AcrobotEpisode::outcome() const {
  Outcome o;
  o.reward = static_cast<double>(decisions_);
  o.decisions = decisions_;
  o.simulated_s = time_s();
  o.success = reached_;
  o.end_cause = reached_ ? "goal" : (decisions_ >= params_.max_decisions ? "limit" : "running");
  o.terminal_state.assign(observation_.begin(), observation_.end());
  return o;
}

ObservationBounds AcrobotTask::observation_bounds() const {
  ObservationBounds b = ObservationBounds::open(4);
  b.low[0] = b.low[1] = -kPi;
  b.high[0] = b.high[1] = kPi;
  if (params_.model.velocity_limits) {
    b.low[2] = -(b.high[2] = params_.model.max_dtheta1);
    b.low[3] = -(b.high[3] = params_.model.max_dtheta2);
  }
  return b;
}

void AcrobotEpisode::observe() { observation_ = state_.as_array(); }

void AcrobotEpisode::record_frame(double torque) {
  if (recording_ != nullptr)
    record_decision(*recording_, time_s(), state_, torque, reached_, decisions_);
}

void check_start(const State& s, const Model& m, const std::string& who) {
  for (double v : s.as_array())
    if (!std::isfinite(v)) throw std::invalid_argument(who + " start state values must be finite");
  if (m.velocity_limits &&
      (std::abs(s.dtheta1) > m.max_dtheta1 || std::abs(s.dtheta2) > m.max_dtheta2)) {
    throw std::invalid_argument(
        who + " start rates must lie within |dtheta1| <= " + std::to_string(m.max_dtheta1) +
        " and |dtheta2| <= " + std::to_string(m.max_dtheta2) +
        " rad/s (the saturation limits, which the observation bounds are), got " +
        std::to_string(s.dtheta1) + ", " + std::to_string(s.dtheta2));
  }
}

void begin_recording(AcrobotTrajectory& t, int case_id, std::string engine, const Model& m,
                     double decision_interval_s) {
  t.case_id = case_id;
  t.engine = std::move(engine);
  t.l1 = m.l1;
  t.l2 = m.l2;
  t.lc = m.lc1;
  t.decision_interval_s = decision_interval_s;
  t.frames.clear();
  t.reached = false;
  t.decisions = 0;
}

void record_decision(AcrobotTrajectory& t, double time_s, const State& s, double torque,
                     bool reached, int decisions) {
  t.frames.push_back(frame_of(time_s, s, torque));
  t.reached = reached;
  t.decisions = decisions;
}

}  // namespace testbed::acrobot
