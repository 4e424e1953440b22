#pragma once
// Hand-built SBB populations for the tests: symbionts whose bid is one input, so which
// member wins is known for any state.
#include <vector>

#include "evolve/sbb/model.hpp"

namespace testbed::sbb::test {

// A program whose bid is input k, with `extra` effective instructions that leave it
// unchanged (each multiplies R0 by input `one`, which the tests set to 1).
inline lgp::Program bid_input(int k, int inputs, int extra = 0, int one = 0) {
  std::vector<lgp::Instruction> code{lgp::encode(true, lgp::add, 0, k)};
  for (int i = 0; i < extra; ++i) code.push_back(lgp::encode(true, lgp::mul, 0, one));
  return lgp::Program(code, 8, inputs);
}

inline void add_symbiont(Population& p, Id id, int action, lgp::Program program,
                         int birth_gen = 0) {
  Symbiont s;
  s.id = id;
  s.action = action;
  s.program = std::move(program);
  s.birth_gen = birth_gen;
  p.symbionts.emplace(id, std::move(s));
}

inline void add_host(Population& p, Id id, std::vector<Id> members, int birth_gen = 0) {
  Host h;
  h.id = id;
  h.birth_gen = birth_gen;
  h.members = std::move(members);
  p.add_host(std::move(h));
}

}  // namespace testbed::sbb::test
