#pragma once
// NEAT crossover and compatibility distance (specs/neat.md sections 4, 5).
#include "core/rng.hpp"
#include "evolve/neat/genome.hpp"
#include "evolve/neat/params.hpp"

namespace testbed::neat {

// Matching genes from a random parent ("multipoint") or with the parents' mean weight
// ("average"); disjoint and excess genes from the fitter parent (on equal fitness the
// one with fewer genes; canonical mode: from both at random); a gene disabled in either
// parent is disabled in the child with probability 0.75; a gene whose link the child
// already has is skipped.
Genome crossover(const Genome& mom, double mom_fitness, const Genome& dad, double dad_fitness,
                 bool average, const Params& p, Rng& rng);

// delta = c1 E / N + c2 D / N + c3 W, W the mean |difference| of the matching genes'
// mutation numbers; N = 1 (C++) or, canonically, the larger gene count (1 below 20).
double compatibility(const Genome& a, const Genome& b, const Params& p);

}  // namespace testbed::neat
