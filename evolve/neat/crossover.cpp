#include "evolve/neat/crossover.hpp"

#include <algorithm>
#include <cmath>

namespace testbed::neat {

namespace {

bool child_has_link(const Genome& child, const LinkGene& g) {
  return std::any_of(child.links.begin(), child.links.end(), [&](const LinkGene& l) {
    if (l.in == g.in && l.out == g.out && l.recurrent == g.recurrent) return true;
    return !l.recurrent && !g.recurrent && l.in == g.out &&
           l.out == g.in;  // the reverse of a feed-forward link
  });
}

void take(Genome& child, const Genome& from, LinkGene gene) {
  if (child_has_link(child, gene)) return;
  for (int id : {gene.in, gene.out}) child.add_node(*from.node(id));
  child.links.push_back(gene);  // walked in innovation order: stays sorted
}

}  // namespace

Genome crossover(const Genome& mom, double mom_fitness, const Genome& dad, double dad_fitness,
                 bool average, const Params& p, Rng& rng) {
  const bool mom_better = mom_fitness > dad_fitness ||
                          (mom_fitness == dad_fitness && mom.links.size() < dad.links.size());
  const bool tie = mom_fitness == dad_fitness && p.canonical_paper;
  Genome child;
  // Every sensor and output of the parents (they share them) is in the child.
  for (const NodeGene& n : mom.nodes)
    if (n.kind != NodeKind::hidden) child.nodes.push_back(n);
  std::size_t i = 0, j = 0;
  while (i < mom.links.size() || j < dad.links.size()) {
    const LinkGene* a = i < mom.links.size() ? &mom.links[i] : nullptr;
    const LinkGene* b = j < dad.links.size() ? &dad.links[j] : nullptr;
    if (a && b && a->innovation == b->innovation) {
      LinkGene g = rng.bernoulli(0.5) ? *a : *b;
      if (average) {
        g.weight = 0.5 * (a->weight + b->weight);
        g.mutation_num = 0.5 * (a->mutation_num + b->mutation_num);
        const LinkGene& ends = rng.bernoulli(0.5) ? *a : *b;
        g.in = ends.in, g.out = ends.out, g.recurrent = ends.recurrent;
      }
      g.enabled = true;
      if ((!a->enabled || !b->enabled) && rng.bernoulli(0.75)) g.enabled = false;
      take(child, mom, g);  // matching genes join the same nodes in both parents
      ++i, ++j;
      continue;
    }
    // Disjoint or excess: the gene with the smaller innovation (or the only one left).
    const bool from_mom = a && (!b || a->innovation < b->innovation);
    const LinkGene& g = from_mom ? *a : *b;
    from_mom ? ++i : ++j;
    const bool keep = tie ? rng.bernoulli(0.5) : (from_mom == mom_better);
    if (keep) take(child, from_mom ? mom : dad, g);
  }
  return child;
}

double compatibility(const Genome& a, const Genome& b, const Params& p) {
  double excess = 0, disjoint = 0, weight_diff = 0, matching = 0;
  std::size_t i = 0, j = 0;
  const int a_max = a.links.empty() ? 0 : a.links.back().innovation;
  const int b_max = b.links.empty() ? 0 : b.links.back().innovation;
  while (i < a.links.size() || j < b.links.size()) {
    if (i < a.links.size() && j < b.links.size() &&
        a.links[i].innovation == b.links[j].innovation) {
      weight_diff += std::fabs(a.links[i].mutation_num - b.links[j].mutation_num);
      ++matching, ++i, ++j;
    } else if (j >= b.links.size() ||
               (i < a.links.size() && a.links[i].innovation < b.links[j].innovation)) {
      (a.links[i].innovation > b_max ? excess : disjoint) += 1;
      ++i;
    } else {
      (b.links[j].innovation > a_max ? excess : disjoint) += 1;
      ++j;
    }
  }
  double n = 1.0;
  if (p.canonical_paper) {
    n = static_cast<double>(std::max(a.links.size(), b.links.size()));
    if (n < 20) n = 1.0;
  }
  const double mean_diff = matching > 0 ? weight_diff / matching : 0.0;  // guarded (spec section 5)
  return p.c1 * excess / n + p.c2 * disjoint / n + p.c3 * mean_diff;
}

}  // namespace testbed::neat
