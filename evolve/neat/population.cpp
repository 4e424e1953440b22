#include "evolve/neat/population.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "evolve/neat/crossover.hpp"
#include "evolve/neat/genome_json.hpp"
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

Population::Population(const Params& params, const Json& doc, int inputs, int outputs,
                       std::string_view source)
    : params_(params), innovations_(1, 1) {
  load_json(doc, inputs, outputs, source);
}

// First fit against each species' first member; otherwise a new (novel) species.
void Population::speciate(std::size_t organism, std::vector<Species>& into) {
  const Genome& g = organisms_[organism].genome;
  for (Species& s : into) {
    if (compatibility(g, organisms_[static_cast<std::size_t>(s.members.front())].genome, params_) <
        params_.compat_threshold) {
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
  adjust_fitness();
  allot_offspring();
  rank_and_mark();
  const std::size_t old_count = organisms_.size();
  std::vector<Species> next_species = reproduce(rng);
  retire_parents(old_count, next_species);
  innovations_.end_generation();
  ++generation_;
}

// Fitness adjusted per species (section 7, steps 1-7): sorted, stagnant and obliterated
// species penalised, shared by size; who survives to mate.
void Population::adjust_fitness() {
  for (Species& s : species_) {
    std::stable_sort(s.members.begin(), s.members.end(), [&](int a, int b) {
      return organisms_[static_cast<std::size_t>(a)].fitness >
             organisms_[static_cast<std::size_t>(b)].fitness;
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
    const auto survivors =
        static_cast<std::size_t>(std::floor(params_.survival_threshold * size + 1.0));
    for (std::size_t k = 0; k < s.members.size(); ++k)
      organisms_[static_cast<std::size_t>(s.members[k])].eliminate = k >= survivors;
  }
}

// Offspring allocation, with the fractional remainder carried across species.
void Population::allot_offspring() {
  const int n = params_.population;
  double total = 0.0;
  for (const Organism& o : organisms_) total += o.adjusted;
  const double average = total / static_cast<double>(organisms_.size());
  double skim = 0.0;
  int allotted = 0;
  for (Species& s : species_) {
    double whole = 0.0, frac = 0.0;
    for (int m : s.members) {
      const double e =
          average > 0 ? organisms_[static_cast<std::size_t>(m)].adjusted / average : 0.0;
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
}

// Species ranked by their best raw fitness: the champion marked, delta coding when the
// best has not improved for dropoff_age + 5 generations, and every 30 generations the
// worst old species marked for obliteration.
void Population::rank_and_mark() {
  const int n = params_.population;
  std::vector<Species*> ranked;
  for (Species& s : species_) ranked.push_back(&s);
  std::stable_sort(ranked.begin(), ranked.end(), [&](const Species* a, const Species* b) {
    return organisms_[static_cast<std::size_t>(a->members.front())].fitness >
           organisms_[static_cast<std::size_t>(b->members.front())].fitness;
  });
  const double best_now =
      organisms_[static_cast<std::size_t>(ranked.front()->members.front())].fitness;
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
}

// Reproduction; children are appended after the parents and speciated at birth against
// the old representatives. Returns the next generation's species.
std::vector<Species> Population::reproduce(Rng& rng) {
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
  return next_species;
}

// Drops the parents (the first `old_count` organisms): renumbers children to 0.., removes
// representatives and empty species, ages the rest.
void Population::retire_parents(std::size_t old_count, std::vector<Species>& next_species) {
  std::vector<Organism> children(
      std::make_move_iterator(organisms_.begin() + static_cast<std::ptrdiff_t>(old_count)),
      std::make_move_iterator(organisms_.end()));
  std::vector<Species> survivors;
  for (Species& s : next_species) {
    std::vector<int> members;
    for (int m : s.members)
      if (static_cast<std::size_t>(m) >= old_count)
        members.push_back(m - static_cast<int>(old_count));
    if (members.empty()) continue;
    s.members = std::move(members);
    if (s.novel)
      s.novel = false;
    else
      ++s.age;
    survivors.push_back(std::move(s));
  }
  organisms_ = std::move(children);
  species_ = std::move(survivors);
}

Genome Population::offspring_of(const Species& s, std::size_t index, Rng& rng, Innovations& inn) {
  std::vector<const Organism*> pool;
  for (int m : s.members)
    if (!organisms_[static_cast<std::size_t>(m)].eliminate)
      pool.push_back(&organisms_[static_cast<std::size_t>(m)]);
  const Organism& champ = organisms_[static_cast<std::size_t>(s.members.front())];
  const int super_left = s.super_champ_offspring - static_cast<int>(index);
  if (super_left > 0) {  // delta coding: all from the champion, the last one unchanged
    Genome g = champ.genome;
    if (super_left > 1) {
      if (rng.bernoulli(0.8) || params_.p_add_link == 0.0)
        mutate_weights(g, params_, rng);
      else
        mutate_add_link(g, inn, params_, rng);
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
      const auto k = static_cast<std::size_t>(
          std::lround(std::max(z, 0.0) * static_cast<double>(ranked.size() - 1)));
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

const Organism* Population::find(std::uint64_t genome_id) const {
  for (const Organism& o : organisms_)
    if (o.genome.id == genome_id) return &o;
  return nullptr;
}

Json Population::to_json() const {
  Json organisms = Json::array(), species = Json::array();
  for (const Organism& o : organisms_) organisms.push_back(genome_to_json(o.genome));
  for (const Species& s : species_)
    species.push_back({{"id", s.id},
                       {"age", s.age},
                       {"age_of_last_improvement", s.age_of_last_improvement},
                       {"best_fitness_ever", s.best_fitness_ever},
                       {"novel", s.novel},
                       {"obliterate", s.obliterate},
                       {"members", s.members}});
  return Json{{"generation", generation_},
              {"next_innovation", innovations_.next_innovation()},
              {"next_node", innovations_.next_node()},
              {"next_species", next_species_},
              {"next_genome", next_genome_},
              {"highest_fitness", highest_fitness_},
              {"highest_last_changed", highest_last_changed_},
              {"organisms", organisms},
              {"species", species}};
}

void Population::load_json(const Json& doc, int inputs, int outputs, std::string_view src) {
  constexpr long kMax = std::numeric_limits<int>::max();
  const std::string w = "neat population: ";
  auto integer = [&](const char* key, long lo, long hi) {
    return json_integer_field(doc, key, src, w, lo, hi);
  };
  generation_ = static_cast<int>(integer("generation", 1, kMax));
  innovations_ = Innovations(static_cast<int>(integer("next_innovation", 1, kMax)),
                             static_cast<int>(integer("next_node", 1, kMax)));
  next_species_ = static_cast<int>(integer("next_species", 1, kMax));
  next_genome_ =
      static_cast<std::uint64_t>(integer("next_genome", 1, std::numeric_limits<long>::max()));
  highest_fitness_ = json_number_field(doc, "highest_fitness", src, w, 0, 1e300);
  highest_last_changed_ = static_cast<int>(integer("highest_last_changed", 0, kMax));
  organisms_.clear();
  const Json& orgs = json_field(doc, "organisms", src, w);
  if (!orgs.is_array() || static_cast<int>(orgs.size()) != params_.population)
    json_error(src, w + "'organisms' must hold neat.population = " +
                        std::to_string(params_.population) + " genomes");
  for (std::size_t k = 0; k < orgs.size(); ++k) {
    Organism o;
    o.genome = genome_from_json(orgs[k], inputs, outputs, src,
                                w + "organisms[" + std::to_string(k) + "]: ");
    if (o.genome.id >= next_genome_)
      json_error(src, w + "'next_genome' is not above every genome id");
    organisms_.push_back(std::move(o));
  }
  species_.clear();
  std::vector<char> placed(organisms_.size(), 0);
  for (const Json& js : json_field(doc, "species", src, w)) {
    Species s;
    s.id = static_cast<int>(
        json_integer(json_field(js, "id", src, w), src, w + "species id", 1, kMax));
    s.age = static_cast<int>(
        json_integer(json_field(js, "age", src, w), src, w + "species age", 0, kMax));
    s.age_of_last_improvement =
        static_cast<int>(json_integer_field(js, "age_of_last_improvement", src, w, 0, kMax));
    s.best_fitness_ever = json_number_field(js, "best_fitness_ever", src, w, 0, 1e300);
    s.novel = json_boolean_field(js, "novel", src, w);
    s.obliterate = json_boolean_field(js, "obliterate", src, w);
    for (const Json& m : json_field(js, "members", src, w)) {
      const long i =
          json_integer(m, src, w + "species member", 0, static_cast<long>(organisms_.size()) - 1);
      if (placed[static_cast<std::size_t>(i)]++)
        json_error(src, w + "an organism is in two species");
      s.members.push_back(static_cast<int>(i));
    }
    if (s.members.empty()) json_error(src, w + "a species has no members");
    species_.push_back(std::move(s));
  }
  if (std::find(placed.begin(), placed.end(), 0) != placed.end())
    json_error(src, w + "an organism is in no species");
}

}  // namespace testbed::neat
