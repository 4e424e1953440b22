#pragma once
// Task card: doublepole-v1 (kDoublePoleTaskId, trajectory/task_list.hpp)
//   A cart on a 4.8 m track with a 1 m and a 0.1 m pole hinged on it (Wieland's
//   equations; the NEAT paper's benchmark), run by the RK4 reference or ODE (engine.hpp).
//   Actions: force_levels pushes evenly spaced over [-10, 10] N (default 2: -10, +10 N).
//     NEAT's paper drove a continuous force from one output; a policy here picks an index.
//   Observation, with velocities (DPV): x / 4.8, dx / 2, theta1 / 0.52, dtheta1 / 2,
//     theta2 / 0.52, dtheta2 / 2 (NEAT 1.2.1's scaling); without (DPNV): x / 4.8,
//     theta1 / 0.52, theta2 / 0.52.
//   Reward: DPV, the decisions balanced; DPNV, Gruau's damping fitness
//     0.1 t / 1000 + 0.9 * 0.75 / sum over the last 100 decisions of
//     (|x| + |dx| + |theta1| + |dtheta1|), the second term 0 before t = 100 (Gruau,
//     Whitley & Pyeatt 1996, as NEAT uses it).
//   Start: at rest, the long pole at 0.07 rad (4 degrees); or a given 6-value state.
//   End: |x| > 2.4 m or either pole past 36 degrees, tested after every decision; or
//     max_decisions (DPV 100 000, DPNV 1 000) balanced: success.
//   Decisions: every 0.02 s, two 0.01 s integration steps.
//   Versions: v1, the first.
#include <array>
#include <memory>
#include <vector>

#include "sims/doublepole/engine.hpp"
#include "sims/task.hpp"
#include "trajectory/doublepole.hpp"

namespace testbed::doublepole {

// The benchmark's tests of a controller (Gruau, Whitley & Pyeatt 1996, as the NEAT paper
// runs them): balance 100 000 decisions from the standard start; then, from each of the
// 625 generalisation starts, balance 1 000; 200 of them pass.
inline constexpr int kLongTest = 100000;
inline constexpr int kGeneralisationSteps = 1000;
inline constexpr int kGeneralisationNeeded = 200;
// The 625 starts: x, dx, theta1, dtheta1 each at 0.05, 0.25, 0.5, 0.75 and 0.95 of
// +-2.16 m, +-1.35 m/s, +-3.6 degrees, +-8.6 degrees/s; the short pole upright at rest.
std::vector<std::vector<double>> generalisation_starts();

class DoublePoleEpisode final : public Episode {
 public:
  explicit DoublePoleEpisode(const Params& params);

  // `start` is empty (the benchmark's start) or the 6 state variables (state.hpp order).
  void reset(std::span<const double> start, Rng rng) override;
  void reset(const State& start);
  std::span<const double> observation() const override {
    return std::span<const double>(observation_.data(), params_.velocities ? 6 : 3);
  }
  int num_actions() const override { return params_.force_levels; }
  void step(int action) override;
  bool done() const override { return failed_ || decisions_ >= params_.max_decisions; }
  Outcome outcome() const override;
  // +1 for every decision balanced.
  double reward_clock() const override { return static_cast<double>(balanced_); }

  const State& state() const { return state_; }
  int balanced() const { return balanced_; }
  bool failed() const { return failed_; }
  // Gruau's damping fitness of the episode so far (the DPNV reward).
  double damping_fitness() const;
  // Records frames into `t` from the next reset on (nullptr stops recording).
  void record_to(DoublePoleTrajectory* t) { recording_ = t; }

 private:
  void observe();
  void record_frame(double force);

  Params params_;
  std::unique_ptr<Engine> engine_;
  State state_;
  std::array<double, 6> observation_{};
  int decisions_ = 0, balanced_ = 0;
  bool failed_ = false;
  std::array<double, 100> jiggle_{};  // |x| + |dx| + |theta1| + |dtheta1| of the last 100
  DoublePoleTrajectory* recording_ = nullptr;
};

class DoublePoleTask final : public Task {
 public:
  explicit DoublePoleTask(const Params& params) : params_(params) {}
  std::string name() const override { return "doublepole"; }
  int observation_size() const override { return params_.velocities ? 6 : 3; }
  // observation_bounds: none. The terminal observation lies past the track's end or the
  // failure angle by what one decision moved it, which no limit on the rates bounds.
  int num_actions() const override { return params_.force_levels; }
  std::unique_ptr<Episode> make_episode() const override {
    return std::make_unique<DoublePoleEpisode>(params_);
  }
  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace testbed::doublepole
