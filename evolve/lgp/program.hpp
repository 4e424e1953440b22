#pragma once
// Linear GP programs of the SBB symbionts (specs/sbb.md section 2). An instruction is a
// 23-bit word: bit 0 mode (0 register source, 1 input source), bits 1-3 op, bits 4-6
// destination register, bits 7-22 source index (taken modulo the register count or the
// input size). Registers are cleared before every run; after every executed instruction
// a non-finite destination becomes 0. The program's output (its bid) is R0. Only the
// structurally effective instructions (those that can reach R0) are executed.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/rng.hpp"

namespace testbed::lgp {

using Instruction = std::uint32_t;
inline constexpr int kInstructionBits = 23;
inline constexpr Instruction kInstructionMask = (1u << kInstructionBits) - 1;
inline constexpr int kMaxRegisters = 8;  // the dst field has 3 bits

enum Op : int { add = 0, sub = 1, mul = 2, div = 3, cos = 4, ln = 5, exp = 6, cond = 7 };

struct Decoded {
  bool from_input;
  int op;
  int dst;
  int src;  // raw 16-bit source field
};
inline Decoded decode(Instruction i) {
  return Decoded{(i & 1u) != 0, static_cast<int>((i >> 1) & 7u), static_cast<int>((i >> 4) & 7u),
                 static_cast<int>((i >> 7) & 0xFFFFu)};
}
inline Instruction encode(bool from_input, int op, int dst, int src) {
  return (from_input ? 1u : 0u) | (static_cast<Instruction>(op) << 1) |
         (static_cast<Instruction>(dst) << 4) | (static_cast<Instruction>(src) << 7);
}
inline bool is_unary(int op) { return op == cos || op == ln || op == exp; }

class Program {
 public:
  Program() = default;
  // `registers` in [1, 8]; `inputs` >= 1 is the size of every input vector it will see.
  Program(std::vector<Instruction> code, int registers, int inputs);

  // R0 after running the effective instructions on `input` (input.size() == inputs()).
  double run(std::span<const double> input) const;

  const std::vector<Instruction>& code() const { return code_; }
  int registers() const { return registers_; }
  int inputs() const { return inputs_; }
  // Number of effective instructions, and of distinct inputs they read.
  int effective_size() const { return static_cast<int>(effective_.size()); }
  int inputs_read() const { return inputs_read_; }
  // True when instruction i is effective.
  bool effective(std::size_t i) const { return is_effective_[i]; }

 private:
  struct Step {
    int op, dst, src;  // src resolved: a register index, or an input index
    bool from_input;
  };
  void mark_effective();

  std::vector<Instruction> code_;
  std::vector<Step> effective_;
  std::vector<bool> is_effective_;
  int registers_ = kMaxRegisters;
  int inputs_ = 1;
  int inputs_read_ = 0;
};

// A random instruction: each of the 23 bits set with probability 1/2.
Instruction random_instruction(Rng& rng);
// Length uniform in [1, max_size], random instructions (spec section 2.6).
Program random_program(int max_size, int registers, int inputs, Rng& rng);

struct Variation {
  double p_delete = 0.5, p_add = 0.5, p_mutate = 1.0, p_swap = 1.0;
  int max_size = 48;
};
// One variation call of spec section 2.7: delete, add, mutate (one bit), swap, each at
// most once, repeated until at least one fired. Returns the changed program.
Program vary(const Program& p, const Variation& v, Rng& rng);

}  // namespace testbed::lgp
