#include "evolve/neat/neat_stored_policy.hpp"

#include <cstdio>

#include "core/format.hpp"
#include "evolve/neat/genome_json.hpp"

namespace testbed::neat {

namespace {

// After each decision: the output activations and the action they gave.
class TracedNetwork final : public Policy {
 public:
  explicit TracedNetwork(std::unique_ptr<NeatPolicy> net) : net_(std::move(net)) {}
  std::string name() const override { return net_->name(); }
  int act(std::span<const double> observation) override {
    const int a = net_->act(observation);
    std::printf("  outputs:");
    for (double y : net_->outputs()) std::printf(" %.6g", y);
    std::printf("  -> action %d\n", net_->last_action());
    return a;
  }

 private:
  std::unique_ptr<NeatPolicy> net_;
};

class StoredNeat final : public StoredPolicy {
 public:
  StoredNeat(std::shared_ptr<const Genome> g, const Wiring& w)
      : genome_(std::move(g)), wiring_(w) {}
  std::string_view algorithm() const override { return "neat"; }
  std::string_view kind() const override { return "a NEAT genome"; }

  Json to_json() const override {
    Json policy = genome_to_json(*genome_);
    policy["input_encoding"] = encoding_name(wiring_.encoding);
    // Written only when not the argmax and not 1, which files before the options meant.
    if (wiring_.decoding != Decoding::argmax)
      policy["output_decoding"] = decoding_name(wiring_.decoding);
    if (wiring_.bias != 1.0) policy["bias_input"] = wiring_.bias;
    return policy;
  }

  std::unique_ptr<Policy> make_policy() const override { return network(); }
  std::unique_ptr<Policy> make_traced_policy() const override {
    return std::make_unique<TracedNetwork>(network());
  }

  std::string describe() const override {
    long enabled = 0, recurrent = 0, hidden = 0;
    for (const LinkGene& l : genome_->links) {
      enabled += l.enabled;
      recurrent += l.enabled && l.recurrent;
    }
    for (const NodeGene& n : genome_->nodes) hidden += n.kind == NodeKind::hidden;
    return formatted(
        "  genome %llu: %zu nodes (%ld hidden), %zu links (%ld enabled, %ld recurrent)\n",
        static_cast<unsigned long long>(genome_->id), genome_->nodes.size(), hidden,
        genome_->links.size(), enabled, recurrent);
  }

  // Every gene, enabled or not: the genome's size as NEAT counts it.
  std::vector<std::pair<std::string, double>> sizes() const override {
    const auto nodes = static_cast<double>(genome_->nodes.size());
    const auto links = static_cast<double>(genome_->links.size());
    return {{"nodes", nodes}, {"links", links}, {"nodes-links", nodes + links}};
  }

  // Sensors on the left, outputs on the right; disabled links dashed, recurrent ones red.
  std::string dot() const override {
    std::string s = "digraph genome {\n  rankdir=LR;\n";
    for (const NodeGene& n : genome_->nodes) {
      const char* shape =
          n.kind == NodeKind::hidden ? "circle" : (n.sensor() ? "box" : "doublecircle");
      const char* what = n.kind == NodeKind::input    ? "in"
                         : n.kind == NodeKind::bias   ? "bias"
                         : n.kind == NodeKind::output ? "out"
                                                      : "";
      s += formatted("  n%d [shape=%s, label=\"%s %d\"];\n", n.id, shape, what, n.id);
    }
    for (const LinkGene& l : genome_->links)
      s += formatted("  n%d -> n%d [label=\"%.3g\"%s%s];\n", l.in, l.out, l.weight,
                     l.enabled ? "" : ", style=dashed", l.recurrent ? ", color=red" : "");
    return s + "}\n";
  }

 private:
  std::unique_ptr<NeatPolicy> network() const {
    return std::make_unique<NeatPolicy>(*genome_, wiring_);
  }

  std::shared_ptr<const Genome> genome_;
  Wiring wiring_;
};

std::shared_ptr<const StoredPolicy> read(const Json& policy, int observation_size, int num_actions,
                                         const std::string& src) {
  const Json& e = json_field(policy, "input_encoding", src, "policy: ");
  if (e != "raw" && !(e == "sincos" && observation_size == 4))
    json_error(src,
               "policy: 'input_encoding' must be \"raw\", or \"sincos\" for a 4-input (acrobot) "
               "policy");
  Wiring w{.encoding = e == "raw" ? Encoding::raw : Encoding::sincos, .actions = num_actions};
  if (policy.contains("output_decoding")) {
    const Json& d = policy["output_decoding"];
    if (d != "argmax" && d != "level")
      json_error(src, "policy: 'output_decoding' must be \"argmax\" or \"level\"");
    w.decoding = d == "level" ? Decoding::level : Decoding::argmax;
  }
  // The range of the neat.bias_input key.
  if (policy.contains("bias_input"))
    w.bias = json_number(policy["bias_input"], src, "policy: bias_input", -1e6, 1e6);
  return stored_policy(std::make_shared<const Genome>(genome_from_json(
                           policy, encoded_size(w.encoding, observation_size),
                           decoded_size(w.decoding, num_actions), src, "policy: ")),
                       w);
}

}  // namespace

std::shared_ptr<const StoredPolicy> stored_policy(std::shared_ptr<const Genome> genome,
                                                  const Wiring& wiring) {
  return std::make_shared<StoredNeat>(std::move(genome), wiring);
}

}  // namespace testbed::neat

namespace testbed {
const StoredPolicyFormat kNeatPolicyFormat{"neat", neat::read};
}  // namespace testbed
