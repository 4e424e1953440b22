#include "evolve/neat/mutation.hpp"

#include <algorithm>
#include <vector>

namespace testbed::neat {

namespace {
double signed_uniform(Rng& rng) { return rng.uniform(-1.0, 1.0); }
}  // namespace

void mutate_weights(Genome& g, const Params& p, Rng& rng) {
  const double power = p.weight_power;
  if (p.canonical_paper) {
    // Paper: each weight perturbed with 90 %, replaced with 10 %.
    for (LinkGene& l : g.links) {
      const double amount = signed_uniform(rng) * power;
      l.weight = rng.bernoulli(0.9) ? l.weight + amount : amount;
      l.weight = std::clamp(l.weight, -kMaxWeight, kMaxWeight);
      l.mutation_num = l.weight;
    }
    return;
  }
  const bool severe = rng.bernoulli(0.5);
  const std::size_t n = g.links.size();
  const double tail_start = 0.8 * static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    LinkGene& l = g.links[k];
    double perturb = 1.0, replace = 1.0;  // cumulative bands of one uniform draw
    if (severe) {
      perturb = 0.7;
      replace = 0.9;
    } else if (n >= 10 && static_cast<double>(k) > tail_start) {
      perturb = 0.5;
      replace = 0.7;
    }
    const double amount = signed_uniform(rng) * power;
    const double choice = rng.uniform01();
    if (choice < perturb)
      l.weight += amount;
    else if (choice < replace)
      l.weight = amount;
    l.weight = std::clamp(l.weight, -kMaxWeight, kMaxWeight);
    l.mutation_num = l.weight;
  }
}

bool mutate_add_node(Genome& g, Innovations& inn, Rng& rng) {
  if (g.links.empty()) return false;
  for (int tries = 0; tries < 20; ++tries) {
    LinkGene& old = g.links[rng.below(g.links.size())];
    const NodeGene* in = g.node(old.in);
    if (!old.enabled || in->kind == NodeKind::bias) continue;
    old.enabled = false;
    const LinkGene split = old;  // copy: add_link below may move the vector
    const Innovations::Split s = inn.split(split.in, split.out, split.innovation);
    g.add_node({s.node, NodeKind::hidden});
    g.add_link(LinkGene{split.in, s.node, 1.0, true, split.recurrent, s.in_innovation, 1.0});
    g.add_link(
        LinkGene{s.node, split.out, split.weight, true, false, s.out_innovation, split.weight});
    return true;
  }
  return false;
}

bool path_exists(const Genome& g, int from, int to) {
  // Walk backwards from `to` over incoming enabled non-recurrent links looking for
  // `from`. The C++ walk has no visited set and gives up after nodes^2 visits, which can
  // miss a path in a dense genome and let a "feed-forward" link close a cycle; with the
  // visited set the answer is exact and the cap is never reached.
  std::vector<int> stack{to}, seen{to};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (n == from) return true;
    for (const LinkGene& l : g.links)
      if (l.out == n && l.enabled && !l.recurrent &&
          std::find(seen.begin(), seen.end(), l.in) == seen.end()) {
        seen.push_back(l.in);
        stack.push_back(l.in);
      }
  }
  return false;
}

bool mutate_add_link(Genome& g, Innovations& inn, const Params& p, Rng& rng) {
  const bool recurrent_only = rng.bernoulli(p.p_recur_only);
  std::vector<int> targets;
  for (const NodeGene& n : g.nodes)
    if (!n.sensor()) targets.push_back(n.id);
  if (targets.empty()) return false;
  auto exists = [&](int in, int out, bool recurrent) {
    return std::any_of(g.links.begin(), g.links.end(), [&](const LinkGene& l) {
      return l.in == in && l.out == out && l.recurrent == recurrent;
    });
  };
  for (int tries = 0; tries < p.newlink_tries; ++tries) {
    int in, out;
    if (recurrent_only && rng.bernoulli(0.5)) {
      in = out = targets[rng.below(targets.size())];  // a self-loop
    } else {
      in = g.nodes[rng.below(g.nodes.size())].id;
      out = targets[rng.below(targets.size())];
    }
    // A link out -> ... -> in already there means in -> out closes a cycle.
    const bool closes_cycle = in == out || path_exists(g, out, in);
    if (recurrent_only != closes_cycle) continue;
    if (exists(in, out, recurrent_only)) continue;
    const auto [innovation, weight] = inn.link(in, out, recurrent_only, rng.uniform(-1.0, 1.0));
    g.add_link(LinkGene{in, out, weight, true, recurrent_only, innovation, weight});
    return true;
  }
  return false;
}

void mutate_toggle_enable(Genome& g, Rng& rng) {
  if (g.links.empty()) return;
  LinkGene& l = g.links[rng.below(g.links.size())];
  if (!l.enabled) {
    l.enabled = true;
    return;
  }
  // Disable only if its source keeps another enabled outlet.
  const bool other = std::any_of(g.links.begin(), g.links.end(), [&](const LinkGene& k) {
    return &k != &l && k.in == l.in && k.enabled;
  });
  if (other) l.enabled = false;
}

void mutate_reenable(Genome& g) {
  for (LinkGene& l : g.links)
    if (!l.enabled) {
      l.enabled = true;
      return;
    }
}

void mutate(Genome& g, Innovations& inn, const Params& p, Rng& rng) {
  if (rng.bernoulli(p.p_add_node)) {
    mutate_add_node(g, inn, rng);
  } else if (rng.bernoulli(p.p_add_link)) {
    mutate_add_link(g, inn, p, rng);
  } else {
    if (rng.bernoulli(p.p_link_weights)) mutate_weights(g, p, rng);
    if (rng.bernoulli(p.p_toggle_enable)) mutate_toggle_enable(g, rng);
    if (rng.bernoulli(p.p_reenable)) mutate_reenable(g);
  }
}

}  // namespace testbed::neat
