#include "sims/acrobot/episode.hpp"

#include <stdexcept>
#include <string>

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
  reset(State{start[0], start[1], start[2], start[3]});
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
    recording_->case_id = params_.case_id;
    recording_->engine = std::string(engine_name(params_.engine));
    recording_->l1 = params_.model.l1;
    recording_->l2 = params_.model.l2;
    recording_->lc = params_.model.lc1;
    recording_->decision_interval_s = params_.decision_interval_s;
    recording_->frames.clear();
    recording_->reached = false;
    recording_->decisions = 0;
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

void AcrobotEpisode::observe() { observation_ = state_.as_array(); }

void AcrobotEpisode::record_frame(double torque) {
  if (recording_ == nullptr) return;
  recording_->frames.push_back(frame_of(time_s(), state_, torque));
  recording_->reached = reached_;
  recording_->decisions = decisions_;
}

}  // namespace testbed::acrobot
