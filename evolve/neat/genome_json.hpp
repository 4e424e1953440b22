#pragma once
// NEAT genomes as JSON, for policy files and checkpoints; reading validates every node
// kind, link endpoint and weight, naming the file.
#include <string>
#include <string_view>

#include "core/json_file.hpp"
#include "evolve/neat/genome.hpp"

namespace testbed::neat {

Json genome_to_json(const Genome& g);
// `inputs`/`outputs` must match the genome's sensors and outputs.
Genome genome_from_json(const Json& doc, int inputs, int outputs, std::string_view source,
                        const std::string& where);

}  // namespace testbed::neat
