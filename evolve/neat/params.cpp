#include "evolve/neat/params.hpp"

#include "core/config.hpp"

namespace testbed::neat {

Params read_params(ConfigReader& c) {
  Params p;
  p.population = static_cast<int>(c.integer("neat.population", p.population, 2, 1000000));
  p.c1 = c.real("neat.c1", p.c1, 0.0, 1e6);
  p.c2 = c.real("neat.c2", p.c2, 0.0, 1e6);
  p.c3 = c.real("neat.c3", p.c3, 0.0, 1e6);
  p.compat_threshold = c.real("neat.compat_threshold", p.compat_threshold, 1e-9, 1e6);
  p.survival_threshold = c.real("neat.survival_threshold", p.survival_threshold, 1e-9, 1.0);
  p.p_link_weights = c.real("neat.p_link_weights", p.p_link_weights, 0.0, 1.0);
  p.weight_power = c.real("neat.weight_power", p.weight_power, 0.0, 100.0);
  p.p_toggle_enable = c.real("neat.p_toggle_enable", p.p_toggle_enable, 0.0, 1.0);
  p.p_reenable = c.real("neat.p_reenable", p.p_reenable, 0.0, 1.0);
  p.p_add_node = c.real("neat.p_add_node", p.p_add_node, 0.0, 1.0);
  p.p_add_link = c.real("neat.p_add_link", p.p_add_link, 0.0, 1.0);
  p.p_recur_only = c.real("neat.p_recur_only", p.p_recur_only, 0.0, 1.0);
  p.p_mate_only = c.real("neat.p_mate_only", p.p_mate_only, 0.0, 1.0);
  p.p_mutate_only = c.real("neat.p_mutate_only", p.p_mutate_only, 0.0, 1.0);
  p.dropoff_age = static_cast<int>(c.integer("neat.dropoff_age", p.dropoff_age, 1, 1000000));
  p.newlink_tries = static_cast<int>(c.integer("neat.newlink_tries", p.newlink_tries, 1, 100000));
  p.p_interspecies = c.real("neat.p_interspecies", p.p_interspecies, 0.0, 1.0);
  p.p_mate_multipoint = c.real("neat.p_mate_multipoint", p.p_mate_multipoint, 0.0, 1.0);
  p.canonical_paper = c.boolean("neat.canonical_paper", p.canonical_paper);
  p.obliterate_every_30 = c.boolean("neat.obliterate_every_30", !p.canonical_paper);
  p.sincos_inputs = c.choice("neat.inputs", "raw", {"raw", "sincos"}) == "sincos";
  p.level_output = c.choice("neat.outputs", "argmax", {"argmax", "level"}) == "level";
  p.bias_input = c.real("neat.bias_input", p.bias_input, -1e6, 1e6);
  return p;
}

}  // namespace testbed::neat
