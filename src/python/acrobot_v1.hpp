#pragma once
// Gymnasium's Acrobot-v1 as a task of the seam, so that code written against Acrobot-v1
// can swap in testbed.AcrobotV1 (and its C++ vector) unchanged. Its rules are Gymnasium
// 1.x's classic_control/acrobot.py ("book" dynamics), not the height task's: one RK4 step
// of 0.2 s per decision with torque -1, 0 or +1 and no noise, angles wrapped to [-pi, pi]
// and rates clipped to 4 pi and 9 pi after the step, observation (cos theta1, sin theta1,
// cos theta2, sin theta2, dtheta1, dtheta2), reward -1 a step and 0 on the step that lifts
// the tip above one link length (terminated), truncated after 500 steps. A reset draws the
// four state values uniform in [-0.1, 0.1) from the episode's random stream and rounds
// them to float32 as Gymnasium does (its numpy generator's draws differ from ours; a start
// vector passed in is taken as it is). Built on the acrobot's own book equations
// (sims/acrobot/dynamics.hpp: accelerations_book).
#include <array>
#include <memory>

#include "app/live_recording.hpp"
#include "sims/acrobot/state.hpp"
#include "sims/task.hpp"
#include "trajectory/acrobot.hpp"

namespace testbed::python {

inline constexpr int kAcrobotV1MaxSteps = 500;  // Gymnasium's registration of Acrobot-v1

class AcrobotV1Episode final : public Episode {
 public:
  void reset(std::span<const double> start, Rng rng) override;
  std::span<const double> observation() const override { return observation_; }
  int num_actions() const override { return 3; }
  void step(int action) override;
  bool done() const override { return reached_ || steps_ >= kAcrobotV1MaxSteps; }
  Outcome outcome() const override;
  // Gymnasium's reward summed: -1 for every step but the one that reached the goal.
  double reward_clock() const override { return -static_cast<double>(steps_ - (reached_ ? 1 : 0)); }
  const acrobot::State& state() const { return state_; }
  double time_s() const;
  // Records every step's frame into `t` (nullptr: none), as the height task's episode does,
  // so the acrobot's scene draws it (render_mode="rgb_array").
  void record_to(acrobot::AcrobotTrajectory* t) { recording_ = t; }

 private:
  void observe();
  void record_frame(double torque);
  acrobot::State state_;
  acrobot::AcrobotTrajectory* recording_ = nullptr;
  std::array<double, 6> observation_{};
  int steps_ = 0;
  bool reached_ = false;
};

class AcrobotV1Task final : public Task {
 public:
  std::string name() const override { return "acrobot-v1"; }
  int observation_size() const override { return 6; }
  // Gymnasium's: cosines and sines in [-1, 1], the rates within their clip limits.
  ObservationBounds observation_bounds() const override;
  int num_actions() const override { return 3; }
  std::unique_ptr<Episode> make_episode() const override {
    return std::make_unique<AcrobotV1Episode>();
  }
};

// render_mode="rgb_array": the episode drawn by the acrobot's scene as it is played
// (Acrobot-v1's links are the acrobot's default 1 m, its goal the scene's line one link
// above the pivot), 5 frames a second (a step is 0.2 s). `episode` must be an
// AcrobotV1Episode.
std::unique_ptr<cli::LiveRecording> record_acrobot_v1(Episode& episode);

}  // namespace testbed::python
