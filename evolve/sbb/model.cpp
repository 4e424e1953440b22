#include "evolve/sbb/model.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace testbed::sbb {

namespace {
auto host_position(std::vector<Host>& hosts, Id id) {
  return std::lower_bound(hosts.begin(), hosts.end(), id,
                          [](const Host& h, Id v) { return h.id < v; });
}
}  // namespace

const Host* Population::find_host(Id id) const {
  auto it = std::lower_bound(hosts.begin(), hosts.end(), id,
                             [](const Host& h, Id v) { return h.id < v; });
  return it != hosts.end() && it->id == id ? &*it : nullptr;
}

void Population::add_host(Host h) {
  for (Id m : h.members) ++symbionts.at(m).ref_count;
  auto at = host_position(hosts, h.id);
  if (at != hosts.end() && at->id == h.id)
    throw std::logic_error("sbb: duplicate host id " + std::to_string(h.id));
  hosts.insert(at, std::move(h));
}

void Population::remove_host(Id id) {
  auto at = host_position(hosts, id);
  if (at == hosts.end() || at->id != id)
    throw std::logic_error("sbb: no host " + std::to_string(id));
  for (Id m : at->members) --symbionts.at(m).ref_count;
  hosts.erase(at);
}

void Population::collect_garbage() {
  std::erase_if(symbionts, [](const auto& kv) { return kv.second.ref_count == 0; });
}

void Population::check_invariants() const {
  std::map<Id, int> counts;
  for (const Host& h : hosts) {
    if (!std::is_sorted(h.members.begin(), h.members.end()) ||
        std::adjacent_find(h.members.begin(), h.members.end()) != h.members.end())
      throw std::logic_error("sbb: host " + std::to_string(h.id) +
                             " members not ascending and unique");
    for (Id m : h.members) ++counts[m];
  }
  for (const auto& [id, s] : symbionts)
    if (s.ref_count != (counts.contains(id) ? counts[id] : 0))
      throw std::logic_error("sbb: symbiont " + std::to_string(id) + " ref_count " +
                             std::to_string(s.ref_count) + " but held by " +
                             std::to_string(counts[id]) + " hosts");
  for (const auto& [id, n] : counts)
    if (!symbionts.contains(id))
      throw std::logic_error("sbb: host member " + std::to_string(id) + " missing");
}

}  // namespace testbed::sbb
