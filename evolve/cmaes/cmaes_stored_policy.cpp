#include "evolve/cmaes/cmaes_stored_policy.hpp"

#include <cstdio>

#include "core/format.hpp"

namespace testbed::cmaes {

namespace {

// After each decision: the output values and the action they gave.
class TracedNetwork final : public Policy {
 public:
  explicit TracedNetwork(const Network& net) : net_(net) {}
  std::string name() const override { return net_.name(); }
  int act(std::span<const double> observation) override {
    const int a = net_.act(observation);
    std::printf("  outputs:");
    for (double y : net_.outputs()) std::printf(" %.6g", y);
    std::printf("  -> action %d\n", a);
    return a;
  }

 private:
  NetworkPolicy net_;
};

class StoredNetwork final : public StoredPolicy {
 public:
  explicit StoredNetwork(std::shared_ptr<const Network> net) : net_(std::move(net)) {}
  std::string_view algorithm() const override { return "cmaes"; }
  std::string_view kind() const override { return "a CMA-ES network"; }
  Json to_json() const override { return network_to_json(*net_); }
  std::unique_ptr<Policy> make_policy() const override {
    return std::make_unique<NetworkPolicy>(*net_);
  }
  std::unique_ptr<Policy> make_traced_policy() const override {
    return std::make_unique<TracedNetwork>(*net_);
  }
  std::string describe() const override {
    const Shape& s = net_->shape;
    return formatted("  network: %d inputs and a bias, %d hidden tanh units%s, %d outputs (%s), "
                     "%d weights\n",
                     s.inputs, s.hidden, s.recurrent ? " (recurrent)" : "", s.outputs,
                     std::string(decoding_name(s.decoding)).c_str(), s.weights());
  }
  std::vector<std::pair<std::string, double>> sizes() const override {
    return {{"weights", net_->shape.weights()}, {"hidden", net_->shape.hidden}};
  }
  // Inputs on the left, outputs on the right; recurrent links red.
  std::string dot() const override {
    const Shape& s = net_->shape;
    std::string g = "digraph network {\n  rankdir=LR;\n";
    for (int i = 0; i <= s.inputs; ++i)
      g += formatted("  i%d [shape=box, label=\"%s\"];\n", i,
                     i == s.inputs ? "bias" : formatted("in %d", i).c_str());
    for (int h = 0; h < s.hidden; ++h) g += formatted("  h%d [shape=circle, label=\"h%d\"];\n", h, h);
    if (s.hidden > 0) g += "  hb [shape=box, label=\"bias\"];\n";
    for (int o = 0; o < s.outputs; ++o)
      g += formatted("  o%d [shape=doublecircle, label=\"out %d\"];\n", o, o);
    const double* w = net_->weights.data();
    const auto layer = [&](const char* from, int n_from, const char* to, int n_to,
                           const char* bias) {
      for (int t = 0; t < n_to; ++t) {
        for (int f = 0; f < n_from; ++f)
          g += formatted("  %s%d -> %s%d [label=\"%.3g\"];\n", from, f, to, t, *w++);
        g += formatted("  %s -> %s%d [label=\"%.3g\"];\n", bias, to, t, *w++);
      }
    };
    if (s.hidden == 0) {
      layer("i", s.inputs, "o", s.outputs, formatted("i%d", s.inputs).c_str());
    } else {
      layer("i", s.inputs, "h", s.hidden, formatted("i%d", s.inputs).c_str());
      if (s.recurrent)
        for (int t = 0; t < s.hidden; ++t)
          for (int f = 0; f < s.hidden; ++f)
            g += formatted("  h%d -> h%d [label=\"%.3g\", color=red];\n", f, t, *w++);
      layer("h", s.hidden, "o", s.outputs, "hb");
    }
    return g + "}\n";
  }

 private:
  std::shared_ptr<const Network> net_;
};

}  // namespace

std::shared_ptr<const StoredPolicy> stored_policy(std::shared_ptr<const Network> net) {
  return std::make_shared<StoredNetwork>(std::move(net));
}

}  // namespace testbed::cmaes

namespace testbed {
const StoredPolicyFormat kCmaEsPolicyFormat{
    "cmaes", read_stored<cmaes::StoredNetwork, cmaes::Network, cmaes::network_from_json>};
}
