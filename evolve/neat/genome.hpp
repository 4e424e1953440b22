#pragma once
// NEAT genomes (specs/neat.md sections 1, 2): node genes with global ids, connection
// genes sorted by global innovation number. The bias is an ordinary sensor the network
// sets to 1 every step.
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "core/rng.hpp"

namespace testbed::neat {

enum class NodeKind { input, bias, output, hidden };

struct NodeGene {
  int id;
  NodeKind kind;
  bool sensor() const { return kind == NodeKind::input || kind == NodeKind::bias; }
};

struct LinkGene {
  int in, out;
  double weight;
  bool enabled = true;
  bool recurrent = false;
  int innovation;
  double mutation_num;  // the weight at its last mutation: what compatibility compares (C++)
};

struct Genome {
  std::uint64_t id = 0;
  std::vector<NodeGene> nodes;  // ascending id
  std::vector<LinkGene> links;  // ascending innovation

  int num_inputs() const;  // input sensors (the bias excluded)
  int num_outputs() const;
  const NodeGene* node(int id) const;
  void add_node(NodeGene n);
  void add_link(LinkGene g);  // keeps innovation order
};

// Global counters and the per-generation list of structural innovations: identical
// mutations in one generation share innovation numbers (and an add-link its weight).
class Innovations {
 public:
  Innovations(int next_innovation, int next_node)
      : next_innovation_(next_innovation), next_node_(next_node) {}
  // (innovation, weight) for a new link; `weight` is used only when it is new.
  std::pair<int, double> link(int in, int out, bool recurrent, double weight);
  struct Split {
    int node, in_innovation, out_innovation;
  };
  Split split(int in, int out, int split_innovation);
  void end_generation() { links_.clear(), splits_.clear(); }
  int next_innovation() const { return next_innovation_; }
  int next_node() const { return next_node_; }

 private:
  int next_innovation_, next_node_;
  std::map<std::tuple<int, int, bool>, std::pair<int, double>> links_;
  std::map<std::tuple<int, int, int>, Split> splits_;
};

// Every input and the bias linked to every output, weights uniform in [-1, 1]
// (innovations 1.., node ids: inputs 1..n, bias n+1, outputs after).
Genome start_genome(int inputs, int outputs, Rng& rng);
// The innovation and node counters right after the start genome's.
Innovations start_innovations(int inputs, int outputs);

}  // namespace testbed::neat
