#include "acrobot_v1.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/math.hpp"
#include "render/scenes/acrobot.hpp"
#include "sims/acrobot/dynamics.hpp"
#include "sims/acrobot/episode.hpp"

namespace testbed::python {

namespace {

using acrobot::State;

const acrobot::Model kModel{};  // Gymnasium's constants are the acrobot's defaults
constexpr double kDt = 0.2;
constexpr double kTorques[3] = {-1.0, 0.0, 1.0};

State derivative(const State& s, double torque) {
  const Eigen::Vector2d dd = acrobot::accelerations_book(kModel, s, torque);
  return {s.dtheta1, s.dtheta2, dd[0], dd[1]};
}

State add(const State& s, double h, const State& d) {
  return {s.theta1 + h * d.theta1, s.theta2 + h * d.theta2, s.dtheta1 + h * d.dtheta1,
          s.dtheta2 + h * d.dtheta2};
}

// Gymnasium's wrap(): whole turns off until the angle lies in [-pi, pi].
double wrap(double x) {
  const double turn = 2.0 * kPi;
  while (x > kPi) x -= turn;
  while (x < -kPi) x += turn;
  return x;
}

double clip(double x, double limit) { return std::fmin(std::fmax(x, -limit), limit); }

}  // namespace

ObservationBounds AcrobotV1Task::observation_bounds() const {
  return {{-1.0, -1.0, -1.0, -1.0, -kModel.max_dtheta1, -kModel.max_dtheta2},
          {1.0, 1.0, 1.0, 1.0, kModel.max_dtheta1, kModel.max_dtheta2}};
}

void AcrobotV1Episode::reset(std::span<const double> start, Rng rng) {
  if (!start.empty() && start.size() != 4)
    throw std::invalid_argument("Acrobot-v1 start state needs 4 values, got " +
                                std::to_string(start.size()));
  double s[4];
  for (int i = 0; i < 4; ++i)
    s[i] = start.empty() ? static_cast<double>(static_cast<float>(rng.uniform(-0.1, 0.1)))
                         : start[static_cast<std::size_t>(i)];
  const State start_state{s[0], s[1], s[2], s[3]};
  acrobot::check_start(start_state, kModel, "Acrobot-v1");
  state_ = start_state;
  steps_ = 0;
  reached_ = false;
  observe();
  if (recording_ != nullptr)  // case 0: not one of seed 001's cases
    acrobot::begin_recording(*recording_, 0, "Acrobot-v1 (RK4, book)", kModel, kDt);
}

void AcrobotV1Episode::step(int action) {
  const double torque = kTorques[action];
  record_frame(torque);
  // One classical RK4 step over [0, dt], as Gymnasium's rk4() with t = [0, dt].
  const State k1 = derivative(state_, torque);
  const State k2 = derivative(add(state_, kDt / 2.0, k1), torque);
  const State k3 = derivative(add(state_, kDt / 2.0, k2), torque);
  const State k4 = derivative(add(state_, kDt, k3), torque);
  const auto rk4 = [](double y, double a, double b, double c, double d) {
    return y + kDt / 6.0 * (a + 2.0 * b + 2.0 * c + d);
  };
  State next{rk4(state_.theta1, k1.theta1, k2.theta1, k3.theta1, k4.theta1),
             rk4(state_.theta2, k1.theta2, k2.theta2, k3.theta2, k4.theta2),
             rk4(state_.dtheta1, k1.dtheta1, k2.dtheta1, k3.dtheta1, k4.dtheta1),
             rk4(state_.dtheta2, k1.dtheta2, k2.dtheta2, k3.dtheta2, k4.dtheta2)};
  next.theta1 = wrap(next.theta1);
  next.theta2 = wrap(next.theta2);
  next.dtheta1 = clip(next.dtheta1, kModel.max_dtheta1);
  next.dtheta2 = clip(next.dtheta2, kModel.max_dtheta2);
  state_ = next;
  ++steps_;
  reached_ = -std::cos(state_.theta1) - std::cos(state_.theta2 + state_.theta1) > 1.0;
  observe();
  if (done()) record_frame(0.0);
}

void AcrobotV1Episode::observe() {
  observation_ = {std::cos(state_.theta1), std::sin(state_.theta1), std::cos(state_.theta2),
                  std::sin(state_.theta2), state_.dtheta1,          state_.dtheta2};
}

Outcome AcrobotV1Episode::outcome() const {
  Outcome o;
  o.reward = reward_clock();
  o.decisions = steps_;
  o.simulated_s = steps_ * kDt;
  o.success = reached_;
  o.end_cause = reached_ ? "goal" : (steps_ >= kAcrobotV1MaxSteps ? "limit" : "running");
  o.terminal_state = {state_.theta1, state_.theta2, state_.dtheta1, state_.dtheta2};
  return o;
}

double AcrobotV1Episode::time_s() const { return steps_ * kDt; }

void AcrobotV1Episode::record_frame(double torque) {
  if (recording_ != nullptr)
    acrobot::record_decision(*recording_, time_s(), state_, torque, reached_, steps_);
}

namespace {
// The live frame: the state now, with no torque decided from it yet.
void append_now(const AcrobotV1Episode& e, acrobot::AcrobotTrajectory& t) {
  t.frames.push_back(acrobot::frame_of(e.time_s(), e.state(), 0.0));
}
}  // namespace

std::unique_ptr<cli::LiveRecording> record_acrobot_v1(Episode& episode) {
  using Live = cli::LiveRecordingOf<AcrobotV1Episode, acrobot::AcrobotTrajectory,
                                    render::AcrobotScene>;
  return std::make_unique<Live>(episode, append_now);
}

}  // namespace testbed::python
