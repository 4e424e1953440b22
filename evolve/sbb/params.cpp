#include "evolve/sbb/params.hpp"

#include <string>

#include "core/config.hpp"
#include "core/error.hpp"

namespace testbed::sbb {

Params read_params(ConfigReader& c) {
  Params p;
  p.hosts = static_cast<int>(c.integer("sbb.hosts", p.hosts, 3, 100000));
  p.gap = static_cast<int>(c.integer("sbb.gap", p.gap, 1, 100000));
  if (p.gap >= p.hosts)
    throw ConfigError("sbb.gap = " + std::to_string(p.gap) + " must be smaller than sbb.hosts = " +
                      std::to_string(p.hosts) + " (at least one host survives each generation)");
  p.max_team_size = static_cast<int>(c.integer("sbb.max_team_size", p.max_team_size, 2, 1000));
  p.init_max_team_size = static_cast<int>(c.integer(
      "sbb.init_max_team_size", std::min(p.init_max_team_size, p.max_team_size), 2, 1000));
  if (p.init_max_team_size > p.max_team_size)
    throw ConfigError("sbb.init_max_team_size = " + std::to_string(p.init_max_team_size) +
                      " must be at most sbb.max_team_size = " + std::to_string(p.max_team_size));
  p.pmd = c.real("sbb.pmd", p.pmd, 0.0, 1.0);
  p.pma = c.real("sbb.pma", p.pma, 0.0, 1.0);
  p.pmm = c.real("sbb.pmm", p.pmm, 0.0, 1.0);
  if (p.pmm <= 0.0)
    throw ConfigError(
        "sbb.pmm must be in (0, 1]: every offspring needs at least one mutated symbiont");
  p.pmn = c.real("sbb.pmn", p.pmn, 0.0, 1.0);
  p.registers = static_cast<int>(c.integer("sbb.registers", p.registers, 1, lgp::kMaxRegisters));
  p.program.max_size =
      static_cast<int>(c.integer("sbb.max_program_size", p.program.max_size, 1, 100000));
  p.program.p_delete = c.real("sbb.p_delete", p.program.p_delete, 0.0, 1.0);
  p.program.p_add = c.real("sbb.p_add", p.program.p_add, 0.0, 1.0);
  p.program.p_mutate = c.real("sbb.p_mutate", p.program.p_mutate, 0.0, 1.0);
  p.program.p_swap = c.real("sbb.p_swap", p.program.p_swap, 0.0, 1.0);
  // A bit flip can always fire; the other steps cannot on a program of length 1 (delete,
  // swap) or of maximal length (add), so without it a variation call could loop forever.
  if (p.program.p_mutate <= 0.0)
    throw ConfigError(
        "sbb.p_mutate must be in (0, 1]: it is the one program change that can always happen");
  p.unique_bid_profiles = c.boolean("sbb.unique_bid_profiles", p.unique_bid_profiles);
  p.profile_points = static_cast<int>(c.integer("sbb.profile_points", p.profile_points, 1, 10000));
  p.prune_inactive = c.boolean("sbb.prune_inactive", p.prune_inactive);
  p.literal_action_mutation = c.boolean("sbb.literal_action_mutation", p.literal_action_mutation);
  return p;
}

}  // namespace testbed::sbb
