#pragma once
// NEAT mutation operators (specs/neat.md section 3), as Stanley's C++ v1.2 runs them.
#include "core/rng.hpp"
#include "evolve/neat/genome.hpp"
#include "evolve/neat/params.hpp"

namespace testbed::neat {

inline constexpr double kMaxWeight = 8.0;

// Section 3.2 (rate 1): a "severe" call with probability 1/2; uniform noise in
// [-power, power]; weights clamped to [-8, 8]. The paper's form in canonical mode.
void mutate_weights(Genome& g, const Params& p, Rng& rng);
// Section 3.3; false when no gene could be split.
bool mutate_add_node(Genome& g, Innovations& inn, Rng& rng);
// Section 3.4; false when no new link was found in newlink_tries tries.
bool mutate_add_link(Genome& g, Innovations& inn, const Params& p, Rng& rng);
// Section 3.5.
void mutate_toggle_enable(Genome& g, Rng& rng);
void mutate_reenable(Genome& g);
// Section 3.1: add node, else add link, else weights / toggle / re-enable.
void mutate(Genome& g, Innovations& inn, const Params& p, Rng& rng);

// True when a path of enabled non-recurrent links leads from `from` to `to`: a link
// to -> from would close a cycle.
bool path_exists(const Genome& g, int from, int to);

}  // namespace testbed::neat
