#pragma once
// One level's hosts and symbionts as JSON, shared by policy files and checkpoints.
// Reading validates every id, size, instruction and action, with errors naming the file.
#include <string>
#include <string_view>

#include "core/json_file.hpp"
#include "evolve/sbb/model.hpp"

namespace testbed::sbb {

// With `training_state`, each host also lists its active members (checkpoints).
Json population_to_json(const Population& p, bool training_state);

// `where` prefixes messages ("levels[1]: "); actions must lie in [0, p.num_actions).
Population population_from_json(const Json& doc, int level, int num_actions, int registers,
                                int inputs, std::string_view source, const std::string& where);

}  // namespace testbed::sbb
