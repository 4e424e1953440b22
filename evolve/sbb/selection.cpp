#include "evolve/sbb/selection.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

namespace testbed::sbb {

std::vector<Id> select(Population& pop, const std::map<Id, double>& fitness, int gap) {
  std::vector<const Host*> order;
  for (const Host& h : pop.hosts) {
    if (!fitness.contains(h.id))
      throw std::logic_error("sbb::select: host " + std::to_string(h.id) + " has no fitness");
    order.push_back(&h);
  }
  std::sort(order.begin(), order.end(), [&](const Host* a, const Host* b) {
    return std::make_tuple(fitness.at(a->id), a->birth_gen, a->id) <
           std::make_tuple(fitness.at(b->id), b->birth_gen, b->id);
  });
  std::vector<Id> removed;
  for (int i = 0; i < gap && i < static_cast<int>(order.size()); ++i)
    removed.push_back(order[static_cast<std::size_t>(i)]->id);
  std::sort(removed.begin(), removed.end());
  for (Id id : removed) pop.remove_host(id);
  return removed;
}

int prune_inactive(Population& pop) {
  int dropped = 0;
  for (Host& h : pop.hosts) {
    for (std::size_t i = 0; i < h.members.size() && h.members.size() > 2;) {
      const Id m = h.members[i];
      std::set<int> rest;
      for (Id k : h.members)
        if (k != m) rest.insert(pop.symbionts.at(k).action);
      if (!h.active.contains(m) && rest.size() >= 2) {
        --pop.symbionts.at(m).ref_count;
        h.members.erase(h.members.begin() + static_cast<std::ptrdiff_t>(i));
        ++dropped;
      } else {
        ++i;
      }
    }
  }
  return dropped;
}

}  // namespace testbed::sbb
