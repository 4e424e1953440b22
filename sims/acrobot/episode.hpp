#pragma once
// Task card: acrobot-height-v1 (kAcrobotTaskId, trajectory/task_list.hpp)
//   Two links hanging from a fixed joint, torque at the elbow only (Sutton & Barto;
//   Spong's equations), integrated by ODE or the RK4 reference (engine.hpp).
//   Actions: 3; elbow torque -1, 0, +1 N m (index 0, 1, 2: Gymnasium's order).
//   Observation: 4 state variables (theta1, theta2, their velocities).
//   Reward: the number of decisions taken to reach the goal (max_decisions when it was
//     not reached); lower is better.
//   Start: hanging at rest, or a start state of the point population (start_states.hpp).
//   End: the tip above the goal height, tested after every decision, or max_decisions.
//   Decisions: every 0.2 s (Case 1, 5 Hz, 0.05 s steps) or 0.05 s (Case 2, 20 Hz,
//     0.005 s steps).
//   Versions: v1, every build so far.
#include <array>
#include <memory>
#include <string>

#include "sims/acrobot/engine.hpp"
#include "sims/task.hpp"
#include "trajectory/acrobot.hpp"

namespace testbed::acrobot {

// The recorded frame of state `s` at `time_s`, `torque` (N m) applied from it to the next
// (every acrobot that records: the height task's episodes, Acrobot-v1's, live views).
inline AcrobotFrame frame_of(double time_s, const State& s, double torque) {
  return {time_s, s.theta1, s.theta2, s.dtheta1, s.dtheta2, torque};
}

// Refuses (std::invalid_argument, naming `who`) a start state with a value that is not
// finite, or, where the model saturates the rates, a rate beyond its limit: every later
// state is saturated, and the observation bounds say so.
void check_start(const State& s, const Model& m, const std::string& who);

// A recording begun at an episode's reset: the geometry and timing it is drawn with, no
// frames yet, nothing reached.
void begin_recording(AcrobotTrajectory& t, int case_id, std::string engine, const Model& m,
                     double decision_interval_s);
// The frame of a decision instant appended, and the episode's result so far.
void record_decision(AcrobotTrajectory& t, double time_s, const State& s, double torque,
                     bool reached, int decisions);

inline constexpr int kNumActions = 3;
// Action index -> elbow torque: 0 -> -1, 1 -> 0, 2 -> +1 N m (Gymnasium's order).
inline double torque_of_action(int a) { return static_cast<double>(a - 1); }

class AcrobotEpisode final : public Episode {
 public:
  explicit AcrobotEpisode(const Params& params);

  // `start` is empty (hanging at rest) or (theta1, theta2, dtheta1, dtheta2).
  void reset(std::span<const double> start, Rng rng) override;
  void reset(const State& start);
  std::span<const double> observation() const override { return observation_; }
  int num_actions() const override { return kNumActions; }
  void step(int action) override;
  bool done() const override { return reached_ || decisions_ >= params_.max_decisions; }
  Outcome outcome() const override;
  // Sutton & Barto's reward: -1 per decision until the goal.
  double reward_clock() const override { return -static_cast<double>(decisions_); }

  const Params& params() const { return params_; }
  const State& state() const { return state_; }
  int decisions() const { return decisions_; }
  bool reached() const { return reached_; }
  double time_s() const { return decisions_ * params_.decision_interval_s; }
  // Highest tip position over every integration-step instant so far (m above the hands).
  double max_tip_height() const { return max_height_; }

  // Records frames into `t` from the next reset on (nullptr stops recording).
  void record_to(AcrobotTrajectory* t) { recording_ = t; }

 private:
  void observe();
  void record_frame(double torque);

  Params params_;
  std::unique_ptr<Engine> engine_;
  State state_;
  std::array<double, 4> observation_{};
  int decisions_ = 0;
  bool reached_ = false;
  double max_height_ = 0.0;
  AcrobotTrajectory* recording_ = nullptr;
};

class AcrobotTask final : public Task {
 public:
  explicit AcrobotTask(const Params& params) : params_(params) {}
  std::string name() const override { return "acrobot"; }
  int observation_size() const override { return 4; }
  // Angles wrapped to [-pi, pi]; rates within the saturation limits where they apply.
  ObservationBounds observation_bounds() const override;
  int num_actions() const override { return kNumActions; }
  std::unique_ptr<Episode> make_episode() const override {
    return std::make_unique<AcrobotEpisode>(params_);
  }
  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace testbed::acrobot
