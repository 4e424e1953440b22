#pragma once
// NEAT parameters (specs/neat.md section 10: the acrobot seed's .ne values are the
// defaults). `canonical_paper` switches every rule where Stanley & Miikkulainen 2002 and
// Stanley's C++ v1.2 disagree to the paper's form; the default is the C++ behaviour.
namespace testbed {
class ConfigReader;
}

namespace testbed::neat {

struct Params {
  int population = 150;
  double c1 = 1.0, c2 = 1.0, c3 = 0.4;  // excess, disjoint, weight difference
  double compat_threshold = 3.0;
  double survival_threshold = 0.2;
  double p_link_weights = 0.9;
  double weight_power = 2.5;
  double p_toggle_enable = 0.01;
  double p_reenable = 0.001;
  double p_add_node = 0.03;
  double p_add_link = 0.05;
  double p_recur_only = 0.1;
  double p_mate_only = 0.2;
  double p_mutate_only = 0.25;
  int dropoff_age = 15;
  int newlink_tries = 20;
  double p_interspecies = 0.001;
  double p_mate_multipoint = 0.6;  // else multipoint average
  bool obliterate_every_30 = true;
  bool canonical_paper = false;
  bool sincos_inputs = false;  // acrobot: angles as sine and cosine (neat_policy.hpp)
  // The bias sensor's value. 1 by default; NEAT 1.2.1's pole-balancing code feeds 0.5
  // (docs/doublepole.md), which the double-pole configs set.
  double bias_input = 1.0;
  bool level_output = false;  // one output picking the action by its value (neat_policy.hpp)
};

// Reads neat.*; ConfigError names the key and what is allowed.
Params read_params(ConfigReader& config);

}  // namespace testbed::neat
