#pragma once
// SBB parameters (specs/sbb.md section 11), read from the config's [sbb] table.
#include <cstdint>

#include "evolve/lgp/program.hpp"

namespace testbed {
class ConfigReader;
}

namespace testbed::sbb {

struct Params {
  int hosts = 80;               // H: hosts after breeding
  int gap = 40;                 // Hgap: hosts replaced per generation
  int max_team_size = 15;       // omega
  int init_max_team_size = 5;   // initial sizes grow towards [2, this] (section 4)
  double pmd = 0.7, pma = 0.7;  // decay of the remove / add loops (sections 6.1, 6.2)
  double pmm = 0.2, pmn = 0.1;  // clone-and-mutate a member; give the clone a new action
  int registers = 8;
  lgp::Variation program;           // p_delete, p_add, p_mutate, p_swap, max_size (48)
  bool unique_bid_profiles = true;  // section 2.8
  int profile_points = 50;
  bool prune_inactive = true;  // section 8
  // Section 6.3: false draws a new action among the others; true is the literal draw
  // that may return the old action.
  bool literal_action_mutation = false;
};

// Reads sbb.* and checks the relations between them (gap < hosts, omega >= 2, ...);
// every failure is a ConfigError naming the key and what is allowed.
Params read_params(ConfigReader& config);

}  // namespace testbed::sbb
