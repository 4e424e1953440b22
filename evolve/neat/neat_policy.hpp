#pragma once
// A NEAT genome behind the Policy interface: one network activation per decision
// (specs/neat.md section 9), argmax of the outputs; the network starts flushed, so a
// fresh policy per episode starts without recurrent state. When an output never
// activates (a genome whose outputs no enabled link reaches) the action is 0.
#include <string>

#include "evolve/neat/network.hpp"
#include "evolve/policy.hpp"

namespace testbed::neat {

class NeatPolicy final : public Policy {
 public:
  explicit NeatPolicy(const Genome& g) : network_(g), id_(g.id) {}
  std::string name() const override { return "neat genome " + std::to_string(id_); }
  int act(std::span<const double> observation) override {
    last_ = network_.activate(observation) ? network_.argmax() : 0;
    return last_;
  }
  std::span<const double> outputs() const { return network_.outputs(); }
  int last_action() const { return last_; }

 private:
  Network network_;
  std::uint64_t id_;
  int last_ = 0;
};

}  // namespace testbed::neat
