#pragma once
// A policy maps an observation to an action index. SBB hosts, NEAT networks, Sarsa
// learners and hand-coded baselines all sit behind this one interface.
#include <span>
#include <string>

namespace testbed {

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  // Not const: a learner may update itself, a random policy draws from its stream.
  virtual int act(std::span<const double> observation) = 0;
  // For learners (Sarsa), from the rollout loop: before every act(), which agent decides
  // and the task's reward clock (Episode::reward_clock); once the episode has ended, the
  // final clock. Others ignore them.
  virtual void begin_decision(int /*agent*/, double /*clock*/) {}
  virtual void end_episode(double /*clock*/) {}
};

}  // namespace testbed
