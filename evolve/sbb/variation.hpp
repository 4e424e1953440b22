#pragma once
// Initialisation of a level (specs/sbb.md section 4) and host variation (section 6):
// offspring are made from survivors by removing members, adding members of the pool and
// replacing members by mutated clones; no crossover. Every host keeps two members with
// different actions at every step (section 3, our guard on both rules).
#include <cstdint>

#include "core/rng.hpp"
#include "evolve/sbb/model.hpp"
#include "evolve/sbb/params.hpp"
#include "evolve/sbb/profiles.hpp"

namespace testbed::sbb {

// How often the guards fired (logged per generation).
struct VariationStats {
  long clones = 0;
  long profile_retries = 0;     // extra program variations to reach a unique profile
  long profile_give_ups = 0;    // clones kept after kProfileRetries without a unique profile
  long action_guard_skips = 0;  // action changes skipped to keep two distinct actions
};

inline constexpr int kProfileRetries = 100;
inline constexpr int kActionRedraws = 10;

class Breeder {
 public:
  // `inputs`: the observation size; `profiles` may be empty (no uniqueness check then).
  Breeder(const Params& params, int inputs, IdCounters& ids, const ProfileArchive& profiles);

  // A new level: H - Hgap hosts of two or more random symbionts, then offspring up to H.
  void initialise(Population& pop, int generation, Rng& rng);
  // Offspring of the current hosts (the survivors) until there are H hosts.
  void breed(Population& pop, int generation, Rng& rng);

  const VariationStats& stats() const { return stats_; }

 private:
  Host offspring(Population& pop, const std::vector<Id>& parents, const std::vector<Id>& pool,
                 int generation, Rng& rng);
  Symbiont new_symbiont(lgp::Program program, int action, int generation, Rng& rng);
  bool unique(const std::vector<double>& profile) const;

  Params params_;
  int inputs_;
  IdCounters& ids_;
  const ProfileArchive& archive_;
  // Profiles, on the archive's current points, of the symbionts in the population and
  // of those made this round; rebuilt at the start of each round.
  std::map<Id, std::vector<double>> profiles_;
  VariationStats stats_;
};

}  // namespace testbed::sbb
