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
};

}  // namespace testbed
