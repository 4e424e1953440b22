#include "evolve/neat/genome.hpp"

#include <algorithm>

namespace testbed::neat {

int Genome::num_inputs() const {
  return static_cast<int>(std::count_if(
      nodes.begin(), nodes.end(), [](const NodeGene& n) { return n.kind == NodeKind::input; }));
}
int Genome::num_outputs() const {
  return static_cast<int>(std::count_if(
      nodes.begin(), nodes.end(), [](const NodeGene& n) { return n.kind == NodeKind::output; }));
}

const NodeGene* Genome::node(int id) const {
  auto it = std::lower_bound(nodes.begin(), nodes.end(), id,
                             [](const NodeGene& n, int v) { return n.id < v; });
  return it != nodes.end() && it->id == id ? &*it : nullptr;
}

void Genome::add_node(NodeGene n) {
  auto it = std::lower_bound(nodes.begin(), nodes.end(), n.id,
                             [](const NodeGene& a, int v) { return a.id < v; });
  if (it != nodes.end() && it->id == n.id) return;
  nodes.insert(it, n);
}

void Genome::add_link(LinkGene g) {
  auto it = std::upper_bound(links.begin(), links.end(), g.innovation,
                             [](int v, const LinkGene& a) { return v < a.innovation; });
  links.insert(it, g);
}

std::pair<int, double> Innovations::link(int in, int out, bool recurrent, double weight) {
  auto [it, fresh] = links_.try_emplace({in, out, recurrent}, next_innovation_, weight);
  if (fresh) ++next_innovation_;
  return it->second;
}

Innovations::Split Innovations::split(int in, int out, int split_innovation) {
  auto [it, fresh] = splits_.try_emplace({in, out, split_innovation},
                                         Split{next_node_, next_innovation_, next_innovation_ + 1});
  if (fresh) {
    ++next_node_;
    next_innovation_ += 2;
  }
  return it->second;
}

Genome start_genome(int inputs, int outputs, Rng& rng) {
  Genome g;
  for (int i = 1; i <= inputs; ++i) g.nodes.push_back({i, NodeKind::input});
  g.nodes.push_back({inputs + 1, NodeKind::bias});
  for (int o = 0; o < outputs; ++o) g.nodes.push_back({inputs + 2 + o, NodeKind::output});
  int innovation = 1;
  for (int o = 0; o < outputs; ++o)
    for (int i = 1; i <= inputs + 1; ++i) {
      const double w = rng.uniform(-1.0, 1.0);
      g.links.push_back(LinkGene{i, inputs + 2 + o, w, true, false, innovation++, w});
    }
  return g;
}

Innovations start_innovations(int inputs, int outputs) {
  return Innovations((inputs + 1) * outputs + 1, inputs + 2 + outputs);
}

}  // namespace testbed::neat
