#pragma once
// The SBB data model (specs/sbb.md section 1). Symbionts are shared by id between the
// hosts of one level and never edited once a host holds them; everything is keyed and
// iterated by id, never by address, so a run's result does not depend on memory layout.
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "evolve/lgp/program.hpp"

namespace testbed::sbb {

using Id = std::uint64_t;

struct Symbiont {
  Id id = 0;
  lgp::Program program;
  int action = 0;  // atomic action, or (level >= 1) index of a library host
  int birth_gen = 0;
  int ref_count = 0;  // hosts of this level holding it
};

struct Host {
  Id id = 0;
  int birth_gen = 0;
  std::vector<Id> members;  // ascending ids, no duplicates, 2 <= size <= omega
  std::set<Id> active;      // members that won at least one bid in training
};

// One level's populations. Hosts are kept in ascending id order; a library is a frozen
// Population whose host index is the meta-action id.
struct Population {
  int level = 0;
  int num_actions = 0;
  std::map<Id, Symbiont> symbionts;
  std::vector<Host> hosts;

  const Host* find_host(Id id) const;
  // Adds the host (ascending id), counting its references.
  void add_host(Host h);
  // Removes the host with this id, uncounting its references (symbionts stay).
  void remove_host(Id id);
  // Deletes every symbiont no host holds (section 8).
  void collect_garbage();
  // Throws std::logic_error unless the reference counts match the hosts (section 1).
  void check_invariants() const;
};

// Id counters of a run: ids are never reused, across levels too.
struct IdCounters {
  Id next_host = 1;
  Id next_symbiont = 1;
};

}  // namespace testbed::sbb
