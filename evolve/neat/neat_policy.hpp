#pragma once
// A NEAT genome behind the Policy interface: one network activation per decision
// (specs/neat.md section 9), argmax of the outputs; the network starts flushed, so a
// fresh policy per episode starts without recurrent state. When an output never
// activates (a genome whose outputs no enabled link reaches) the action is 0.
// The acrobot's angles can be fed as sines and cosines (issue 5's option): (theta1,
// theta2, dtheta1, dtheta2) -> (sin theta1, cos theta1, sin theta2, cos theta2, dtheta1,
// dtheta2), so the network sees no jump at +-pi.
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "evolve/neat/network.hpp"
#include "evolve/policy.hpp"

namespace testbed::neat {

enum class Encoding { raw, sincos };
inline std::string_view encoding_name(Encoding e) { return e == Encoding::raw ? "raw" : "sincos"; }
// The network's input count for an observation of `n` values (sincos needs n = 4).
inline int encoded_size(Encoding e, int n) { return e == Encoding::sincos ? n + 2 : n; }

class NeatPolicy final : public Policy {
 public:
  explicit NeatPolicy(const Genome& g, Encoding e = Encoding::raw)
      : network_(g), id_(g.id), encoding_(e) {}
  std::string name() const override { return "neat genome " + std::to_string(id_); }
  int act(std::span<const double> observation) override {
    bool ok;
    if (encoding_ == Encoding::sincos) {
      const std::array<double, 6> in{std::sin(observation[0]), std::cos(observation[0]),
                                     std::sin(observation[1]), std::cos(observation[1]),
                                     observation[2],           observation[3]};
      ok = network_.activate(in);
    } else {
      ok = network_.activate(observation);
    }
    last_ = ok ? network_.argmax() : 0;
    return last_;
  }
  std::span<const double> outputs() const { return network_.outputs(); }
  int last_action() const { return last_; }

 private:
  Network network_;
  std::uint64_t id_;
  Encoding encoding_;
  int last_ = 0;
};

}  // namespace testbed::neat
