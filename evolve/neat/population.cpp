#include "evolve/neat/population.hpp"

#include <algorithm>
#include <cmath>

#include "evolve/neat/crossover.hpp"
#include "evolve/neat/mutation.hpp"

namespace testbed::neat {

namespace {
constexpr double kStagnationPenalty = 0.01;
constexpr int kObliterateEvery = 30;
constexpr int kObliterateMinAge = 20;
constexpr int kChampionCloneOver = 5;  // a species allotted more offspring keeps its champion
}  // namespace

Population::Population(int inputs, int outputs, const Params& params, Rng& rng)
    : params_(params), innovations_(start_innovations(inputs, outputs)) {
  for (int i = 0; i < params.population; ++i) {
    Organism o;
    o.genome = start_genome(inputs, outputs, rng);
    o.genome.id = next_genome_++;
    organisms_.push_back(std::move(o));
  }
  for (std::size_t i = 0; i < organisms_.size(); ++i) speciate(i, species_);
}

// First fit against each species' first member; otherwise a new (novel) species.
void Population::speciate(std::size_t organism, std::vector<Species>& into) {
  const Genome& g = organisms_[organism].genome;
  for (Species& s : into) {
    if (compatibility(g, organisms_[static_cast<std::size_t>(s.members.front())].genome, params_) < params_.compat_threshold) {
      s.members.push_back(static_cast<int>(organism));
      return;
    }
  }
  Species s;
  s.id = next_species_++;
  s.novel = true;
  s.members.push_back(static_cast<int>(organism));
  into.push_back(std::move(s));
}

void Population::epoch(Rng& rng) {
  const int n = params_.population;
  // Adjust fitness per species (section 7, steps 1-7).
  for (Species& s : species_) {
    std::stable_sort(s.members.begin(), s.members.end(), [&](int a, int b) {
      return organisms_[static_cast<std::size_t>(a)].fitness > organisms_[static_cast<std::size_t>(b)].fitness;
    });
    const bool stagnant = s.age - s.age_of_last_improvement + 1 >= params_.dropoff_age;
    const double size = static_cast<double>(s.members.size());
    for (int m : s.members) {
      Organism& o = organisms_[static_cast<std::size_t>(m)];
      o.adjusted = o.fitness;
      if (stagnant || s.obliterate) o.adjusted *= kStagnationPenalty;
      if (o.adjusted < 0.0) o.adjusted = 0.0001;
      o.adjusted /= size;
    }
    const double best = organisms_[static_cast<std::size_t>(s.members.front())].fitness;
    if (best > s.best_fitness_ever) {
      s.best_fitness_ever = best;
      s.age_of_last_improvement = s.age;
    }
    const auto survivors = static_cast<std::size_t>(std::floor(params_.survival_threshold * size + 1.0));
    for (std::size_t k = 0; k < s.members.size(); ++k) organisms_[static_cast<std::size_t>(s.members[k])].eliminate = k >= survivors;
  }
  // Offspring allocation, with the fractional remainder carried across species.
  double total = 0.0;
  for (const Organism& o : organisms_) total += o.adjusted;
  const double average = total / static_cast<double>(organisms_.size());
  double skim = 0.0;
  int allotted = 0;
  for (Species& s : species_) {
    double whole = 0.0, frac = 0.0;
    for (int m : s.members) {
      const double e = average > 0 ? organisms_[static_cast<std::size_t>(m)].adjusted / average : 0.0;
      whole += std::floor(e);
      frac += e - std::floor(e);
      if (frac > 1.0) {
        whole += std::floor(frac);
        frac -= std::floor(frac);
      }
    }
    skim += frac;
    if (skim >= 1.0) {
      whole += std::floor(skim);
      skim -= std::floor(skim);
    }
    s.expected = whole;
    s.super_champ_offspring = 0;
    allotted += static_cast<int>(whole);
  }
  if (allotted < n) {
    Species* most = &species_.front();
    for (Species& s : species_)
      if (s.expected > most->expected) most = &s;
    if (n - allotted == 1) {
      most->expected += 1;
    } else {  // C++ quirk (spec section 7): everything to that species
      for (Species& s : species_) s.expected = 0;
      most->expected = n;
    }
  }
  // Species ranked by their best raw fitness (for delta coding, obliteration, mating).
  std::vector<Species*> ranked;
  for (Species& s : species_) ranked.push_back(&s);
  std::stable_sort(ranked.begin(), ranked.end(), [&](const Species* a, const Species* b) {
    return organisms_[static_cast<std::size_t>(a->members.front())].fitness >
           organisms_[static_cast<std::size_t>(b->members.front())].fitness;
  });
  const double best_now = organisms_[static_cast<std::size_t>(ranked.front()->members.front())].fitness;
  organisms_[static_cast<std::size_t>(ranked.front()->members.front())].champion = true;
  if (best_now > highest_fitness_) {
    highest_fitness_ = best_now;
    highest_last_changed_ = 0;
  } else {
    ++highest_last_changed_;
  }
  if (highest_last_changed_ >= params_.dropoff_age + 5) {  // delta coding
    highest_last_changed_ = 0;
    for (Species& s : species_) s.expected = 0;
    if (ranked.size() > 1) {
      ranked[0]->expected = ranked[0]->super_champ_offspring = n / 2;
      ranked[1]->expected = ranked[1]->super_champ_offspring = n - n / 2;
    } else {
      ranked[0]->expected = ranked[0]->super_champ_offspring = n;
    }
  }
  if (params_.obliterate_every_30 && generation_ % kObliterateEvery == 0) {
    Species* mark = ranked.front();
    for (auto it = ranked.rbegin(); it != ranked.rend(); ++it)
      if ((*it)->age >= kObliterateMinAge) {
        mark = *it;
        break;
      }
    mark->obliterate = true;
  }
  // Reproduction; children are speciated at birth against the old representatives.
  const std::size_t old_count = organisms_.size();
  std::vector<Species> next_species = species_;
  for (Species& s : next_species) s.members = {s.members.front()};  // representative only, for now
  for (std::size_t si = 0; si < species_.size(); ++si) {
    const int count = static_cast<int>(species_[si].expected);
    for (int k = 0; k < count; ++k) {
      Organism child;
      child.genome = offspring_of(species_[si], static_cast<std::size_t>(k), rng, innovations_);
      child.genome.id = next_genome_++;
      organisms_.push_back(std::move(child));
      speciate(organisms_.size() - 1, next_species);
    }
  }
  // Drop the parents: renumber children to 0.., remove representatives and empty species.
  std::vector<Organism> children(std::make_move_iterator(organisms_.begin() + static_cast<std::ptrdiff_t>(old_count)),
                                 std::make_move_iterator(organisms_.end()));
  std::vector<Species> survivors;
  for (Species& s : next_species) {
    std::vector<int> members;
    for (int m : s.members)
      if (static_cast<std::size_t>(m) >= old_count) members.push_back(m - static_cast<int>(old_count));
    if (members.empty()) continue;
    s.members = std::move(members);
    if (s.novel) s.novel = false;
    else ++s.age;
    survivors.push_back(std::move(s));
  }
  organisms_ = std::move(children);
  species_ = std::move(survivors);
  innovations_.end_generation();
  ++generation_;
}

Genome Population::offspring_of(const Species& s, std::size_t index, Rng& rng, Innovations& inn) {
  std::vector<const Organism*> pool;
  for (int m : s.members)
    if (!organisms_[static_cast<std::size_t>(m)].eliminate) pool.push_back(&organisms_[static_cast<std::size_t>(m)]);
  const Organism& champ = organisms_[static_cast<std::size_t>(s.members.front())];
  const int super_left = s.super_champ_offspring - static_cast<int>(index);
  if (super_left > 0) {  // delta coding: all from the champion, the last one unchanged
    Genome g = champ.genome;
    if (super_left > 1) {
      if (rng.bernoulli(0.8) || params_.p_add_link == 0.0) mutate_weights(g, params_, rng);
      else mutate_add_link(g, inn, params_, rng);
    }
    return g;
  }
  if (index == 0 && s.expected > kChampionCloneOver) return champ.genome;
  if (rng.bernoulli(params_.p_mutate_only) || pool.size() == 1) {
    Genome g = pool[rng.below(pool.size())]->genome;
    mutate(g, inn, params_, rng);
    return g;
  }
  const Organism* mom = pool[rng.below(pool.size())];
  const Organism* dad = pool[rng.below(pool.size())];
  if (rng.bernoulli(params_.p_interspecies) && species_.size() > 1) {
    std::vector<const Species*> ranked;
    for (const Species& t : species_) ranked.push_back(&t);
    std::stable_sort(ranked.begin(), ranked.end(), [&](const Species* a, const Species* b) {
      return organisms_[static_cast<std::size_t>(a->members.front())].fitness >
             organisms_[static_cast<std::size_t>(b->members.front())].fitness;
    });
    for (int tries = 0; tries < 5; ++tries) {
      const double z = std::min(rng.normal() / 4.0, 1.0);
      const auto k = static_cast<std::size_t>(std::lround(std::max(z, 0.0) * static_cast<double>(ranked.size() - 1)));
      if (ranked[k] != &s) {
        dad = &organisms_[static_cast<std::size_t>(ranked[k]->members.front())];
        break;
      }
    }
  }
  const bool average = !rng.bernoulli(params_.p_mate_multipoint);
  Genome g = crossover(mom->genome, mom->fitness, dad->genome, dad->fitness, average, params_, rng);
  const bool mate_only = rng.bernoulli(params_.p_mate_only) && mom != dad &&
                         compatibility(mom->genome, dad->genome, params_) != 0.0;
  if (!mate_only) mutate(g, inn, params_, rng);
  return g;
}

}  // namespace testbed::neat
