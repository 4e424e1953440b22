#pragma once
// A NEAT population and its generation step (specs/neat.md sections 6-8), as Stanley's
// C++ v1.2 `Population::epoch` does it: species in creation order, representative = first
// member, stagnation penalty, explicit fitness sharing, survivors chosen before
// reproduction, offspring allocation with the carried remainder, population-level delta
// coding, the every-30-generations obliteration (a switch), champion clones for species
// with more than five offspring, offspring speciated at birth.
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/json_file.hpp"
#include "core/rng.hpp"
#include "evolve/neat/genome.hpp"
#include "evolve/neat/params.hpp"

namespace testbed::neat {

struct Organism {
  Genome genome;
  double fitness = 0.0;  // raw fitness, >= 0 (set by the evaluator)
  double adjusted = 0.0;
  bool eliminate = false;
  bool champion = false;
};

struct Species {
  int id = 0;
  int age = 1;
  int age_of_last_improvement = 0;
  double best_fitness_ever = 0.0;
  bool novel = false;
  bool obliterate = false;
  std::vector<int> members;  // indices into Population::organisms
  double expected = 0;       // offspring allotted this generation
  int super_champ_offspring = 0;
};

class Population {
 public:
  // N copies of the start genome with fresh weights, speciated.
  Population(int inputs, int outputs, const Params& params, Rng& rng);
  // Restored from a checkpoint (to_json); errors name `source`.
  Population(const Params& params, const Json& doc, int inputs, int outputs,
             std::string_view source);

  std::vector<Organism>& organisms() { return organisms_; }
  const std::vector<Organism>& organisms() const { return organisms_; }
  const std::vector<Species>& species() const { return species_; }
  int generation() const { return generation_; }

  // Replaces the evaluated population by the next generation (fitness must be set).
  void epoch(Rng& rng);
  const Organism* find(std::uint64_t genome_id) const;

  // Checkpoints: the whole state between generations (innovation lists are empty then).
  Json to_json() const;

 private:
  void speciate(std::size_t organism, std::vector<Species>& into);
  // epoch()'s steps, in order.
  void adjust_fitness();
  void allot_offspring();
  void rank_and_mark();
  std::vector<Species> reproduce(Rng& rng);
  void retire_parents(std::size_t old_count, std::vector<Species>& next_species);
  void load_json(const Json& doc, int inputs, int outputs, std::string_view source);
  Genome offspring_of(const Species& s, std::size_t index, Rng& rng, Innovations& inn);

  Params params_;
  Innovations innovations_;
  std::vector<Organism> organisms_;
  std::vector<Species> species_;
  int generation_ = 1;
  int next_species_ = 1;
  std::uint64_t next_genome_ = 1;
  double highest_fitness_ = 0.0;
  int highest_last_changed_ = 0;
};

}  // namespace testbed::neat
