#pragma once
// Breeder selection and symbiont bookkeeping (specs/sbb.md sections 7 and 8).
#include <map>
#include <vector>

#include "evolve/sbb/model.hpp"

namespace testbed::sbb {

// Removes the `gap` hosts of lowest fitness (every host must have one). Among equal
// fitness the older host goes first (lower birth generation), then the smaller id, so
// the younger survives (section 7). Returns the removed ids, ascending.
std::vector<Id> select(Population& pop, const std::map<Id, double>& fitness, int gap);

// Drops members that never won a bid from every host, while it keeps more than two
// members and two distinct actions (section 8). Returns how many were dropped.
int prune_inactive(Population& pop);

}  // namespace testbed::sbb
