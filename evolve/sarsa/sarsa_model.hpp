#pragma once
// A learned Sarsa value function frozen as a policy (learning off, greedy), and its JSON
// form for policy files and checkpoints: the tile coder, the parameters and the nonzero
// weights of each agent group as [index, weight] pairs (weights start at 0 and only
// visited tiles change, so this stays far below the 2^20 entries of each table).
#include <memory>
#include <string>
#include <string_view>

#include "core/json_file.hpp"
#include "evolve/sarsa/linear_sarsa.hpp"

namespace testbed::sarsa {

struct Model {
  Params params;
  int num_actions = 0;
  int num_agents = 0;
  std::shared_ptr<const TileCoder> coder;
  ValueFunction values;
};

Json model_to_json(const Model& m);
// Validates sizes, indices and values; errors name `source`.
Model model_from_json(const Json& doc, int inputs, int num_actions, std::string_view source,
                      const std::string& where);

// A greedy policy reading the model (which must outlive it); frozen_agents keeps the type,
// for callers that read its values.
std::unique_ptr<Policy> frozen_policy(const Model& m);
std::unique_ptr<SarsaAgents> frozen_agents(const Model& m);

}  // namespace testbed::sarsa
