#pragma once
// The seam between tasks and policy search (DESIGN.md): a task makes episodes; an episode
// is reset from a start state and a random stream, shows an observation, takes an action
// index and advances to the next decision point, and ends with an outcome. Nothing here
// knows about evolution, and nothing in evolve/ knows which physics engine runs a task.
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/rng.hpp"

namespace testbed {

struct Outcome {
  // What policy search maximises or minimises: keepaway, episode duration in seconds;
  // acrobot, decisions taken to reach the goal (max_decisions when it was not reached).
  double reward = 0.0;
  std::int64_t decisions = 0;
  double simulated_s = 0.0;
  bool success = false;   // acrobot: goal reached
  std::string end_cause;  // "goal", "limit", "out", "taken", ...
  // The terminal state vector used by fitness sharing and reports.
  std::vector<double> terminal_state;
};

class Episode {
 public:
  virtual ~Episode() = default;
  // Starts a new episode. `start` is the task's start-state vector (empty for the task's
  // default start); `rng` is the episode's own stream (noise, random starts).
  virtual void reset(std::span<const double> start, Rng rng) = 0;
  virtual std::span<const double> observation() const = 0;
  virtual int num_actions() const = 0;
  // Applies action index a in [0, num_actions()) until the next decision point.
  virtual void step(int action) = 0;
  virtual bool done() const = 0;
  virtual Outcome outcome() const = 0;
  // For value-function learners: which agent makes the pending decision (keepaway: the
  // keeper with the ball; 0 for single-agent tasks), and the reinforcement-learning reward
  // accumulated so far, so the reward between two decisions of an agent is the
  // difference of the clock (keepaway: cycles elapsed; acrobot: -1 per decision).
  virtual int agent() const { return 0; }
  virtual double reward_clock() const = 0;
};

// Per-variable limits that every observation of a task's episodes lies within, the
// first and the terminal one included; an infinite limit where none holds. Python's
// observation spaces are made from them.
struct ObservationBounds {
  std::vector<double> low, high;
  static ObservationBounds open(int size) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {std::vector<double>(static_cast<std::size_t>(size), -inf),
            std::vector<double>(static_cast<std::size_t>(size), inf)};
  }
};

class Task {
 public:
  virtual ~Task() = default;
  virtual std::string name() const = 0;
  virtual int observation_size() const = 0;
  // No limits unless the task knows some.
  virtual ObservationBounds observation_bounds() const {
    return ObservationBounds::open(observation_size());
  }
  virtual int num_actions() const = 0;
  // Episodes own their world and are reused across resets: creating one may allocate,
  // resetting and stepping do not.
  virtual std::unique_ptr<Episode> make_episode() const = 0;
};

}  // namespace testbed
