#pragma once
// Task card: keepaway-v2 (kKeepawayTaskId, trajectory/task_list.hpp)
//   K keepers (default 3) keep the ball from T takers (default 2) in an L x W region
//   (default 20 x 20 m), in rcssserver 19's physics and noise (Stone, Sutton & Kuhlmann 2005).
//   Decisions: an SMDP. reset() and step() run the fixed behaviours of every player, cycle by
//     cycle, until some keeper with the ball must choose (it sees the ball kickable, is not
//     in the middle of a pass, and can compute its state) or the episode ends. One policy
//     decides for every keeper.
//   Actions: K; 0 = HoldBall, a = pass to the a-th nearest teammate.
//   Observation: the deciding keeper's 4K + 2T - 3 state variables (state_vars.hpp), as
//     its own world model believes them; all zero until the first decision (about 2 % of
//     Random's episodes end before one).
//   Reward: the episode's duration in simulated seconds (10 cycles a second); higher is
//     better.
//   Start: as rcssserver's KeepawayRef::resetField (place_start): keepers within 3 m of
//     three corners, starting from a random keeper (more than three: near the centre),
//     takers within 3 m of the fourth corner, the ball at (-L/2 + 4, -W/2 + 4) m.
//   End: "taken" when a taker has been within kickable distance of the ball for
//     turnover_cycles cycles (4; classic 5; a keeper alone clears the count), "out" when
//     the ball leaves the region, "limit" at keepaway.max_cycles (one simulated hour).
//     The drop-ball rule unsticks a ball that stays put for 100 cycles (its count starts
//     afresh each episode, or runs on as in one server run: set_server_session).
//   Versions: v1, builds before a05dd15: a dash of negative power moved a player
//     backwards (rcssserver 16 and earlier) and no drop-ball rule; v2, a05dd15 and
//     bff000a: rcssserver 17+'s dash power clamp to [0, 100] (profile v19) and its
//     drop-ball rule.
#include <array>
#include <memory>
#include <vector>

#include "sims/keepaway/behaviours.hpp"
#include "sims/keepaway/perception.hpp"
#include "sims/keepaway/rcss_writer.hpp"
#include "sims/keepaway/referee.hpp"
#include "sims/keepaway/state_vars.hpp"
#include "sims/keepaway/world.hpp"
#include "sims/task.hpp"
#include "trajectory/keepaway.hpp"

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
  // The cycles of this episode that ended in the referee's drop ball.
  const std::vector<long>& drop_ball_cycles() const { return drop_ball_cycles_; }
  int keeper_in_slot(int slot) const { return slot_keeper_[static_cast<std::size_t>(slot)]; }

  // Records every cycle into `t` from the next reset on (nullptr: off, and free).
  void record_to(KeepawayTrajectory* t) { recording_ = t; }
  // Records every cycle as rcssserver logs it (state, velocities, command counters) into
  // `e` from the next reset on (nullptr: off).
  void server_log_to(ServerEpisode* e) { server_log_ = e; }

  // One rcssserver run plays its episodes back to back, and its drop-ball rule keeps
  // counting across keepaway's resets: an Always Hold episode, whose ball seldom leaves
  // the start corner, inherits up to 99 cycles from the ones before (docs/keepaway.md).
  // By default every reset starts the count afresh, as a new server would, so that an
  // episode depends only on its stream, never on what this object played before; with
  // `on`, every later reset keeps the count, as in one server run.
  void set_server_session(bool on) { server_session_ = on; }

 private:
  void place_start();
  void advance();
  void perceive();
  // Restricted vision: the framework's say and hear rules.
  void speak();
  void hear_teammate(int i);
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
  std::vector<SayMessage> spoken_;  // restricted vision: every player's message this cycle
  std::vector<Command> commands_;
  std::vector<SkillMemory> skill_memory_;  // per player: its interception and its search
  std::vector<int> last_action_;      // per keeper
  std::vector<long> last_action_at_;  // cycle of that action
  std::array<int, kMaxKeepers> slot_keeper_{};
  std::array<double, kMaxStateVars> state_{};

  bool server_session_ = false;
  bool played_ = false;  // a reset has happened (a session's first starts afresh)
  long cycle_ = 0;
  long decisions_ = 0;
  std::vector<long> drop_ball_cycles_;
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
  ObservationBounds observation_bounds() const override { return state_bounds(params_); }
  int num_actions() const override { return params_.keepers; }
  std::unique_ptr<Episode> make_episode() const override {
    return std::make_unique<KeepawayEpisode>(params_);
  }
  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace testbed::keepaway
