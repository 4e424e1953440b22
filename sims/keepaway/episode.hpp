#pragma once
// Keepaway on the Task/Episode seam, as an SMDP: reset() and step() run the fixed
// behaviours of every player, cycle by cycle, until some keeper with the ball must choose
// (it sees the ball kickable, is not in the middle of a pass, and can compute its state)
// or the episode ends. The observation is that keeper's 4K + 2T - 3 state variables; the
// action is 0 = HoldBall or a = pass to the a-th nearest teammate. One policy decides for
// every keeper. The outcome's reward is the episode's duration in simulated seconds.
#include <array>
#include <memory>
#include <vector>

#include "sims/keepaway/behaviours.hpp"
#include "sims/keepaway/perception.hpp"
#include "sims/keepaway/rcss_writer.hpp"
#include "sims/keepaway/referee.hpp"
#include "sims/keepaway/state_vars.hpp"
#include "sims/keepaway/trajectory.hpp"
#include "sims/keepaway/world.hpp"
#include "sims/task.hpp"

namespace testbed::keepaway {

inline constexpr double kCycleSeconds = 0.1;

class KeepawayEpisode final : public Episode {
 public:
  explicit KeepawayEpisode(const Params& params);

  // Keepaway draws its start from `rng` (spec section 1); `start` must be empty.
  void reset(std::span<const double> start, Rng rng) override;
  std::span<const double> observation() const override {
    return {state_.data(), static_cast<std::size_t>(params_.num_state_vars())};
  }
  int num_actions() const override { return params_.keepers; }
  void step(int action) override;
  bool done() const override { return end_ != EndCause::none; }
  Outcome outcome() const override;
  int agent() const override { return decider_ < 0 ? 0 : decider_; }
  // The framework's SMDP reward: cycles since the keeper's previous decision.
  double reward_clock() const override { return static_cast<double>(cycle_); }

  const Params& params() const { return params_; }
  const World& world() const { return world_; }
  int decider() const { return decider_; }  // keeper whose choice is pending, -1 if none
  long cycles() const { return cycle_; }
  double duration_s() const { return static_cast<double>(cycle_) * kCycleSeconds; }
  EndCause end_cause() const { return end_; }
  int keeper_in_slot(int slot) const { return slot_keeper_[static_cast<std::size_t>(slot)]; }

  // Records every cycle into `t` from the next reset on (nullptr: off, and free).
  void record_to(KeepawayTrajectory* t) { recording_ = t; }
  // Records every cycle as rcssserver logs it (state, velocities, command counters) into
  // `e` from the next reset on (nullptr: off).
  void server_log_to(ServerEpisode* e) { server_log_ = e; }

 private:
  void place_start();
  void advance();
  void perceive();
  void finish_cycle();
  void record_frame();
  void server_log_frame();

  Params params_;
  World world_;
  DropBallReferee drop_ball_;
  Referee referee_;
  Behaviours behaviours_;
  Rng rng_{0};

  std::vector<WorldModel> models_;
  std::vector<View> views_;
  std::vector<Message> said_;  // keepers' messages of the previous cycle
  std::vector<Command> commands_;
  std::vector<InterceptMemory> intercepts_;
  std::vector<int> last_action_;      // per keeper
  std::vector<long> last_action_at_;  // cycle of that action
  std::array<int, kMaxKeepers> slot_keeper_{};
  std::array<double, kMaxStateVars> state_{};

  long cycle_ = 0;
  long decisions_ = 0;
  EndCause end_ = EndCause::none;
  bool perceived_ = false;
  int scan_ = 0;  // next player to choose a command this cycle
  int decider_ = -1;
  int pending_action_ = -1;

  KeepawayTrajectory* recording_ = nullptr;
  ServerEpisode* server_log_ = nullptr;
  std::vector<ServerFrame::Body> server_bodies_;  // counters and flags of the cycle
  std::vector<int> kickers_;
  int pass_from_ = -1, pass_to_ = -1;
};

class KeepawayTask final : public Task {
 public:
  explicit KeepawayTask(const Params& params) : params_(params) {}
  std::string name() const override { return "keepaway"; }
  int observation_size() const override { return params_.num_state_vars(); }
  int num_actions() const override { return params_.keepers; }
  std::unique_ptr<Episode> make_episode() const override {
    return std::make_unique<KeepawayEpisode>(params_);
  }
  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace testbed::keepaway
