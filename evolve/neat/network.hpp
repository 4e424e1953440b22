#pragma once
// The network a genome decodes to, activated as Stanley's C++ v1.2 does (specs/neat.md
// section 9): synchronous passes in which every non-sensor node first sums weight x
// current output over its enabled incoming links, then every node with an active input
// applies the steepened logistic 1 / (1 + exp(-4.924273 x)). The first call after a
// flush repeats passes until every output has activated (at most 20); later calls make
// one pass each, so a signal through k hidden nodes arrives k steps late, and recurrent
// state persists within an episode. Argmax of the outputs picks a discrete action.
#include <span>
#include <vector>

#include "evolve/neat/genome.hpp"

namespace testbed::neat {

inline constexpr double kSigmoidSlope = 4.924273;

class Network {
 public:
  // `bias`: the value the bias sensor holds at every activation.
  explicit Network(const Genome& g, double bias = 1.0);
  // Loads the inputs (and the bias), activates; false when an output never activated
  // within 20 passes.
  bool activate(std::span<const double> inputs);
  std::span<const double> outputs() const { return outputs_; }
  void flush();
  int argmax() const;

 private:
  struct Link {
    int from, to;  // node indices
    double weight;
  };
  int inputs_ = 0;
  int bias_ = -1;
  double bias_value_ = 1.0;
  std::vector<int> sensor_index_;  // node index of each input
  std::vector<int> output_index_;
  std::vector<char> sensor_;
  std::vector<Link> links_;  // grouped by target
  std::vector<double> value_, sum_;
  std::vector<int> count_;  // activations so far
  std::vector<char> active_input_;
  std::vector<double> outputs_;
  bool warmed_up_ = false;
};

}  // namespace testbed::neat
