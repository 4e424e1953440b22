#pragma once
// The fixed-topology network whose weights CMA-ES searches (CMA-NeuroES): the task's
// observation and a bias of 1 in; an optional hidden layer of tanh units, optionally
// recurrent (each hidden unit also sees every hidden unit's previous value, Elman's
// network, for tasks whose observation is not Markov, as the double pole without
// velocities); linear outputs. The action is the argmax of the outputs (the first on a
// tie), or with Decoding::level one output squashed by tanh into [-1, 1] picks among the
// task's actions evenly (-1 the first, +1 the last), as NEAT's level output does.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/json_file.hpp"
#include "evolve/play/policy.hpp"

namespace testbed::cmaes {

enum class Decoding { argmax, level };
std::string_view decoding_name(Decoding d);

struct Shape {
  int inputs = 0;
  int hidden = 0;  // 0: outputs straight from the inputs
  bool recurrent = false;
  int outputs = 0;  // the task's actions, or 1 with Decoding::level
  Decoding decoding = Decoding::argmax;
  int actions = 0;  // the task's

  // The weight vector's length: (inputs + 1) x hidden [+ hidden x hidden] + (hidden + 1)
  // x outputs, or (inputs + 1) x outputs without a hidden layer.
  int weights() const;
  bool operator==(const Shape&) const = default;
};

// The shape a network for `observation_size` inputs and `actions` actions has.
Shape shape_for(int observation_size, int actions, int hidden, bool recurrent, Decoding d);

struct Network {
  Shape shape;
  std::vector<double> weights;  // shape.weights() of them, in the order weights() counts
};

class NetworkPolicy final : public Policy {
 public:
  explicit NetworkPolicy(const Network& net, std::string name = "cmaes network");
  std::string name() const override { return name_; }
  int act(std::span<const double> observation) override;
  const std::vector<double>& outputs() const { return out_; }

 private:
  const Network& net_;
  std::string name_;
  std::vector<double> hidden_, next_hidden_, out_;  // hidden_ starts at 0 each episode
};

Json network_to_json(const Network& net);
// Validates `policy` for these sizes; errors name `source` and the entry.
Network network_from_json(const Json& policy, int observation_size, int num_actions,
                          const std::string& source);

}  // namespace testbed::cmaes
