// NEAT (specs/neat.md): operators on hand-built genomes, the activation schedule, and
// the classic XOR benchmark.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "evolve/neat/crossover.hpp"
#include "evolve/neat/mutation.hpp"
#include "evolve/neat/neat_policy.hpp"
#include "evolve/neat/network.hpp"
#include "evolve/neat/population.hpp"

namespace testbed::neat {
namespace {

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-kSigmoidSlope * x)); }

TEST(NeatGenome, TheStartGenomeLinksEveryInputAndTheBiasToEveryOutput) {
  Rng rng(1);
  const Genome g = start_genome(2, 1, rng);
  ASSERT_EQ(g.links.size(), 3u);
  EXPECT_EQ(g.num_inputs(), 2);
  EXPECT_EQ(g.num_outputs(), 1);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(g.links[k].innovation, static_cast<int>(k) + 1);
    EXPECT_GE(g.links[k].weight, -1.0);
    EXPECT_LE(g.links[k].weight, 1.0);
  }
}

TEST(NeatInnovations, IdenticalMutationsInOneGenerationShareNumbersAndWeights) {
  Innovations inn = start_innovations(2, 1);
  const auto a = inn.link(1, 4, false, 0.3), b = inn.link(1, 4, false, -0.9);
  EXPECT_EQ(a, b);  // same innovation and the first weight
  const auto s1 = inn.split(1, 4, 1), s2 = inn.split(1, 4, 1);
  EXPECT_EQ(s1.node, s2.node);
  EXPECT_EQ(s1.in_innovation, s2.in_innovation);
  inn.end_generation();
  EXPECT_NE(inn.link(1, 4, false, 0.3).first, a.first);  // the counters go on
}

TEST(NeatMutation, AddNodeSplitsAnEnabledNonBiasLink) {
  Rng rng(2);
  Genome g = start_genome(2, 1, rng);
  Innovations inn = start_innovations(2, 1);
  ASSERT_TRUE(mutate_add_node(g, inn, rng));
  int disabled = 0;
  for (const LinkGene& l : g.links) disabled += !l.enabled;
  EXPECT_EQ(disabled, 1);
  EXPECT_EQ(g.links.size(), 5u);
  const LinkGene* old = nullptr;
  for (const LinkGene& l : g.links)
    if (!l.enabled) old = &l;
  EXPECT_NE(g.node(old->in)->kind, NodeKind::bias);
  // in -> new has weight 1, new -> out keeps the old weight.
  const LinkGene& in_new = g.links[3];
  const LinkGene& new_out = g.links[4];
  EXPECT_EQ(in_new.weight, 1.0);
  EXPECT_EQ(new_out.weight, old->weight);
  EXPECT_EQ(in_new.out, new_out.in);
}

TEST(NeatMutation, FeedForwardLinksNeverCloseACycle) {
  Rng rng(3);
  Params p;
  p.p_recur_only = 0.0;
  Genome g = start_genome(3, 2, rng);
  Innovations inn = start_innovations(3, 2);
  for (int i = 0; i < 200; ++i) {
    if (rng.bernoulli(0.3)) mutate_add_node(g, inn, rng);
    mutate_add_link(g, inn, p, rng);
  }
  for (const LinkGene& l : g.links) {
    EXPECT_FALSE(l.recurrent);
    // A path back from the link's target to its source would be a cycle.
    Genome without = g;
    std::erase_if(without.links, [&](const LinkGene& k) { return k.innovation == l.innovation; });
    if (!l.enabled) continue;
    EXPECT_FALSE(path_exists(without, l.out, l.in)) << l.in << "->" << l.out;
  }
}

TEST(NeatCrossover, DisjointAndExcessGenesComeFromTheFitterParent) {
  Rng rng(4);
  Params p;
  Genome a = start_genome(2, 1, rng);
  Genome b = a;
  Innovations inn = start_innovations(2, 1);
  mutate_add_node(a, inn, rng);  // a gains two genes (4, 5)
  const Genome child_a = crossover(a, 2.0, b, 1.0, false, p, rng);
  EXPECT_EQ(child_a.links.size(), 5u);
  const Genome child_b = crossover(a, 1.0, b, 2.0, false, p, rng);
  EXPECT_EQ(child_b.links.size(), 3u);
  // Equal fitness: the parent with fewer genes counts as fitter (C++).
  EXPECT_EQ(crossover(a, 1.0, b, 1.0, false, p, rng).links.size(), 3u);
}

TEST(NeatCompatibility, CountsExcessDisjointAndMeanWeightDifference) {
  Rng rng(5);
  Params p;  // C++: N = 1
  Genome a = start_genome(2, 1, rng);
  Genome b = a;
  b.links[0].mutation_num += 1.0;  // |dW| = 1 on one of 3 matching genes
  EXPECT_NEAR(compatibility(a, b, p), 0.4 * (1.0 / 3.0), 1e-12);
  Innovations inn = start_innovations(2, 1);
  mutate_add_node(a, inn, rng);  // two excess genes in a
  EXPECT_NEAR(compatibility(a, b, p), 1.0 * 2 + 0.4 * (1.0 / 3.0), 1e-12);
}

TEST(NeatNetwork, TheBiasSensorHoldsTheValueItIsGiven) {
  // bias(2) -> out(3) with weight 1; the input is not linked.
  Genome g;
  g.nodes = {{1, NodeKind::input}, {2, NodeKind::bias}, {3, NodeKind::output}};
  g.links = {{2, 3, 1.0, true, false, 1, 1.0}};
  Network one(g), half(g, 0.5);
  ASSERT_TRUE(one.activate(std::vector<double>{7.0}));
  ASSERT_TRUE(half.activate(std::vector<double>{7.0}));
  EXPECT_DOUBLE_EQ(one.outputs()[0], sigmoid(1.0));
  EXPECT_DOUBLE_EQ(half.outputs()[0], sigmoid(0.5));
}

TEST(NeatNetwork, SignalsThroughHiddenNodesArriveOnePassPerHiddenLayerLate) {
  // in(1) -> hidden(4) -> out(3); bias(2) unconnected. First call: passes until the
  // output activates; later calls: one pass each, so the output lags the input.
  Genome g;
  g.nodes = {
      {1, NodeKind::input}, {2, NodeKind::bias}, {3, NodeKind::output}, {4, NodeKind::hidden}};
  g.links = {{1, 4, 1.0, true, false, 1, 1.0}, {4, 3, 1.0, true, false, 2, 1.0}};
  Network net(g);
  ASSERT_TRUE(net.activate(std::vector<double>{1.0}));
  EXPECT_DOUBLE_EQ(net.outputs()[0], sigmoid(sigmoid(1.0)));
  ASSERT_TRUE(net.activate(std::vector<double>{-1.0}));
  EXPECT_DOUBLE_EQ(net.outputs()[0], sigmoid(sigmoid(1.0)));  // still the old input
  ASSERT_TRUE(net.activate(std::vector<double>{-1.0}));
  EXPECT_DOUBLE_EQ(net.outputs()[0], sigmoid(sigmoid(-1.0)));
  net.flush();
  ASSERT_TRUE(net.activate(std::vector<double>{0.0}));
  EXPECT_DOUBLE_EQ(net.outputs()[0], sigmoid(sigmoid(0.0)));
}

TEST(NeatMutation, WeightNoiseIsUniformWithinThePowerAndClampedAtEight) {
  // Pitfall 3: uniform, not Gaussian. Perturbations of 0 stay inside [-2.5, 2.5] and
  // spread over it evenly; repeated perturbation never leaves [-8, 8].
  Rng rng(6);
  Params p;
  Genome g = start_genome(20, 1, rng);
  int low = 0, high = 0, total = 0;
  for (int round = 0; round < 200; ++round) {
    for (LinkGene& l : g.links) l.weight = 0.0;
    mutate_weights(g, p, rng);
    for (const LinkGene& l : g.links) {
      if (l.weight == 0.0) continue;  // left unchanged
      ASSERT_LE(std::fabs(l.weight), p.weight_power);
      low += std::fabs(l.weight) < 1.25;
      high += std::fabs(l.weight) >= 1.25;
      ++total;
    }
  }
  // Uniform: half the magnitudes below power / 2 (a Gaussian of that spread would put far
  // more there); about 4 000 draws give a standard error of 0.008 on the share.
  EXPECT_NEAR(static_cast<double>(low) / total, 0.5, 0.04);
  for (int k = 0; k < 500; ++k) mutate_weights(g, p, rng);
  for (const LinkGene& l : g.links) EXPECT_LE(std::fabs(l.weight), kMaxWeight);
}

TEST(NeatMutation, StructuralMutationsExcludeEveryOtherChange) {
  // Pitfall 4: an offspring that gets a new node gets nothing else.
  Rng rng(8);
  Params p;
  p.p_add_node = 1.0;
  p.p_link_weights = p.p_toggle_enable = p.p_reenable = 1.0;
  Genome g = start_genome(3, 1, rng);
  const Genome before = g;
  Innovations inn = start_innovations(3, 1);
  mutate(g, inn, p, rng);
  ASSERT_EQ(g.links.size(), before.links.size() + 2);
  int changed_weights = 0;
  for (std::size_t i = 0; i < before.links.size(); ++i)
    changed_weights += g.links[i].weight != before.links[i].weight;
  EXPECT_EQ(changed_weights, 0);
}

TEST(NeatPopulation, ASpeciesWithMoreThanFiveOffspringKeepsItsChampionUnchanged) {
  // Pitfall 5: the champion clone. All start genomes share one species, which gets all
  // 30 offspring, so the best genome must reappear with identical genes.
  Params p;
  p.population = 30;
  Rng rng(9);
  Population pop(2, 1, p, rng);
  ASSERT_EQ(pop.species().size(), 1u);
  std::size_t best = 0;
  for (std::size_t i = 0; i < pop.organisms().size(); ++i) {
    pop.organisms()[i].fitness = static_cast<double>(i % 7) + 0.001 * static_cast<double>(i);
    if (pop.organisms()[i].fitness > pop.organisms()[best].fitness) best = i;
  }
  const Genome champion = pop.organisms()[best].genome;
  pop.epoch(rng);
  ASSERT_EQ(pop.organisms().size(), 30u);
  const bool cloned =
      std::any_of(pop.organisms().begin(), pop.organisms().end(), [&](const Organism& o) {
        if (o.genome.links.size() != champion.links.size()) return false;
        for (std::size_t k = 0; k < champion.links.size(); ++k)
          if (o.genome.links[k].weight != champion.links[k].weight ||
              o.genome.links[k].innovation != champion.links[k].innovation)
            return false;
        return true;
      });
  EXPECT_TRUE(cloned);
  for (const Organism& o : pop.organisms())
    EXPECT_NE(o.genome.id, champion.id);  // a new individual, new id
}

// XOR as Stanley's xor experiment scores it: fitness (4 - sum |error|)^2, solved when
// every pattern is on the right side of 0.5. Each pattern: flush, then enough passes for
// the signal to cross the network.
bool xor_fitness(const Genome& g, double& fitness) {
  Network net(g);
  const double in[4][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
  const double want[4] = {0, 1, 1, 0};
  double error = 0.0;
  bool solved = true;
  for (int k = 0; k < 4; ++k) {
    net.flush();
    for (int pass = 0; pass < 10; ++pass) net.activate(std::vector<double>{in[k][0], in[k][1]});
    const double out = net.outputs()[0];
    error += std::fabs(out - want[k]);
    solved = solved && ((out >= 0.5) == (want[k] == 1));
  }
  fitness = (4.0 - error) * (4.0 - error);
  return solved;
}

// Decoding::level: the one output's value in [0, 1] picks among the actions evenly, so a
// sigmoid at 0.5 takes the middle of 5 actions and a saturated one an end.
TEST(NeatPolicy, LevelDecodingPicksTheActionByTheOutputsValue) {
  Rng rng(1);
  Genome g = start_genome(1, 1, rng);
  for (LinkGene& l : g.links) {
    const auto from = std::find_if(g.nodes.begin(), g.nodes.end(),
                                   [&](const NodeGene& n) { return n.id == l.in; });
    l.weight = from->kind == NodeKind::input ? 1.0 : 0.0;
  }
  NeatPolicy policy(g, {.decoding = Decoding::level, .actions = 5});
  const std::vector<double> zero{0.0}, high{5.0}, low{-5.0};
  EXPECT_EQ(policy.act(zero), 2);
  EXPECT_EQ(policy.act(high), 4);
  EXPECT_EQ(policy.act(low), 0);
  // sigmoid(4.9 x) = 0.6 puts 0.6 * 4 = 2.4 nearest to action 2; 0.65 -> 2.6 -> 3.
  const std::vector<double> a{std::log(0.6 / 0.4) / kSigmoidSlope},
      b{std::log(0.65 / 0.35) / kSigmoidSlope};
  EXPECT_EQ(policy.act(a), 2);
  EXPECT_EQ(policy.act(b), 3);
  EXPECT_EQ(decoded_size(Decoding::level, 101), 1);
  EXPECT_EQ(decoded_size(Decoding::argmax, 3), 3);
}

TEST(NeatXor, SolvedInAtLeast90PercentOf20RunsWithin100Generations) {
  Params p;  // the seed's parameters, population 150
  int solved_runs = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng = Rng::stream(seed, {42});
    Population pop(2, 1, p, rng);
    bool solved = false;
    for (int gen = 1; gen <= 100 && !solved; ++gen) {
      for (Organism& o : pop.organisms()) solved = xor_fitness(o.genome, o.fitness) || solved;
      if (!solved) pop.epoch(rng);
    }
    solved_runs += solved;
  }
  EXPECT_GE(solved_runs, 18) << solved_runs << " of 20 runs solved XOR";
  RecordProperty("solved_runs", solved_runs);
}

}  // namespace
}  // namespace testbed::neat
