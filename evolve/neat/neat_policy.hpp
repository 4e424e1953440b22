#pragma once
// A NEAT genome behind the Policy interface: one network activation per decision
// (specs/neat.md section 9), argmax of the outputs, or with Decoding::level one output
// whose value in [0, 1] picks among the task's actions evenly (0 the first, 1 the last:
// a continuous control quantised, as NEAT's double-pole force from one output neuron);
// the network starts flushed, so a
// fresh policy per episode starts without recurrent state. When an output never
// activates (a genome whose outputs no enabled link reaches) the action is 0.
// The acrobot's angles can be fed as sines and cosines (issue 5's option): (theta1,
// theta2, dtheta1, dtheta2) -> (sin theta1, cos theta1, sin theta2, cos theta2, dtheta1,
// dtheta2), so the network sees no jump at +-pi.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "evolve/neat/network.hpp"
#include "evolve/neat/params.hpp"
#include "evolve/play/policy.hpp"

namespace testbed::neat {

enum class Encoding { raw, sincos };
inline std::string_view encoding_name(Encoding e) { return e == Encoding::raw ? "raw" : "sincos"; }
// The network's input count for an observation of `n` values (sincos needs n = 4).
inline int encoded_size(Encoding e, int n) { return e == Encoding::sincos ? n + 2 : n; }

enum class Decoding { argmax, level };
inline std::string_view decoding_name(Decoding d) {
  return d == Decoding::argmax ? "argmax" : "level";
}
// The network's output count for a task of `actions` actions.
inline int decoded_size(Decoding d, int actions) { return d == Decoding::level ? 1 : actions; }

// How a genome's network meets its task: what it reads, how its outputs pick an action
// among the task's `actions` (used by Decoding::level), and the bias sensor's value.
struct Wiring {
  Encoding encoding = Encoding::raw;
  Decoding decoding = Decoding::argmax;
  int actions = 0;
  double bias = 1.0;
};

// The wiring a run's NEAT keys ask for, on a task of `actions` actions.
inline Wiring wiring(const Params& p, int actions) {
  return {p.sincos_inputs ? Encoding::sincos : Encoding::raw,
          p.level_output ? Decoding::level : Decoding::argmax, actions, p.bias_input};
}

class NeatPolicy final : public Policy {
 public:
  explicit NeatPolicy(const Genome& g, const Wiring& w = {})
      : network_(g, w.bias), id_(g.id), wiring_(w) {}
  std::string name() const override { return "neat genome " + std::to_string(id_); }
  int act(std::span<const double> observation) override {
    bool ok;
    if (wiring_.encoding == Encoding::sincos) {
      const std::array<double, 6> in{std::sin(observation[0]), std::cos(observation[0]),
                                     std::sin(observation[1]), std::cos(observation[1]),
                                     observation[2],           observation[3]};
      ok = network_.activate(in);
    } else {
      ok = network_.activate(observation);
    }
    if (!ok)
      last_ = 0;
    else if (wiring_.decoding == Decoding::level)
      last_ =
          std::clamp(static_cast<int>(std::lround(network_.outputs()[0] * (wiring_.actions - 1))),
                     0, wiring_.actions - 1);
    else
      last_ = network_.argmax();
    return last_;
  }
  std::span<const double> outputs() const { return network_.outputs(); }
  int last_action() const { return last_; }

 private:
  Network network_;
  std::uint64_t id_;
  Wiring wiring_;
  int last_ = 0;
};

}  // namespace testbed::neat
