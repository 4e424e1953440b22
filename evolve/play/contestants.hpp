#pragma once
// What an arena scores: a numbered set of individuals (SBB hosts, NEAT genomes), each of
// which makes a fresh policy for one game. Ids are the individuals' own, stable across
// generations, and key the games' random streams.
#include <cstdint>
#include <memory>
#include <vector>

#include "evolve/play/policy.hpp"

namespace testbed::run {

class Contestants {
 public:
  virtual ~Contestants() = default;
  virtual std::size_t size() const = 0;
  virtual std::uint64_t id(std::size_t i) const = 0;
  // A policy for one game of contestant i. `notes`, when not null, receives what the
  // policy reports while it plays (SBB: the members that won a bid).
  virtual std::unique_ptr<Policy> policy(std::size_t i,
                                         std::vector<std::uint64_t>* notes) const = 0;
};

}  // namespace testbed::run
