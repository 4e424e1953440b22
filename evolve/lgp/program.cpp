#include "evolve/lgp/program.hpp"

#include <cmath>
#include <stdexcept>

namespace testbed::lgp {

Program::Program(std::vector<Instruction> code, int registers, int inputs)
    : code_(std::move(code)), registers_(registers), inputs_(inputs) {
  if (registers < 1 || registers > kMaxRegisters)
    throw std::invalid_argument("lgp::Program: registers not in [1, 8]");
  if (inputs < 1) throw std::invalid_argument("lgp::Program: inputs < 1");
  for (Instruction& i : code_) i &= kInstructionMask;
  mark_effective();
}

// Backward pass from R0 (spec section 2.5). Destinations beyond the register count wrap
// like sources do, so every instruction names a real register.
void Program::mark_effective() {
  std::array<bool, kMaxRegisters> needed{};
  needed[0] = true;
  is_effective_.assign(code_.size(), false);
  std::vector<Step> reversed;
  std::vector<char> read(static_cast<std::size_t>(inputs_), 0);
  inputs_read_ = 0;
  for (std::size_t k = code_.size(); k-- > 0;) {
    const Decoded d = decode(code_[k]);
    const int dst = d.dst % registers_;
    if (!needed[static_cast<std::size_t>(dst)]) continue;
    is_effective_[k] = true;
    const int src = d.from_input ? d.src % inputs_ : d.src % registers_;
    reversed.push_back(Step{d.op, dst, src, d.from_input});
    if (is_unary(d.op)) needed[static_cast<std::size_t>(dst)] = false;
    if (d.from_input) {
      if (!read[static_cast<std::size_t>(src)]) ++inputs_read_;
      read[static_cast<std::size_t>(src)] = true;
    } else {
      needed[static_cast<std::size_t>(src)] = true;
    }
  }
  effective_.assign(reversed.rbegin(), reversed.rend());
}

double Program::run(std::span<const double> input) const {
  std::array<double, kMaxRegisters> r{};
  for (const Step& s : effective_) {
    const double x =
        s.from_input ? input[static_cast<std::size_t>(s.src)] : r[static_cast<std::size_t>(s.src)];
    double& d = r[static_cast<std::size_t>(s.dst)];
    switch (s.op) {
      case add:
        d = d + x;
        break;
      case sub:
        d = d - x;
        break;
      case mul:
        d = d * x;
        break;
      case div:
        d = d / x;
        break;
      case cos:
        d = std::cos(x);
        break;
      case ln:
        d = std::log(std::fabs(x));
        break;
      case exp:
        d = std::exp(x);
        break;
      default:
        if (d < x) d = -d;
        break;  // cond
    }
    if (!std::isfinite(d)) d = 0.0;
  }
  return r[0];
}

Instruction random_instruction(Rng& rng) {
  return static_cast<Instruction>(rng.next()) & kInstructionMask;
}

Program random_program(int max_size, int registers, int inputs, Rng& rng) {
  const std::size_t n = 1 + rng.below(static_cast<std::uint64_t>(max_size));
  std::vector<Instruction> code(n);
  for (Instruction& i : code) i = random_instruction(rng);
  return Program(std::move(code), registers, inputs);
}

Program vary(const Program& p, const Variation& v, Rng& rng) {
  std::vector<Instruction> code = p.code();
  const auto max_size = static_cast<std::size_t>(v.max_size);
  for (;;) {
    bool changed = false;
    if (code.size() > 1 && rng.bernoulli(v.p_delete)) {
      code.erase(code.begin() + static_cast<std::ptrdiff_t>(rng.below(code.size())));
      changed = true;
    }
    if (code.size() < max_size && rng.bernoulli(v.p_add)) {
      const auto at = static_cast<std::ptrdiff_t>(rng.below(code.size() + 1));
      code.insert(code.begin() + at, random_instruction(rng));
      changed = true;
    }
    if (rng.bernoulli(v.p_mutate)) {
      code[rng.below(code.size())] ^= 1u << rng.below(kInstructionBits);
      changed = true;
    }
    if (code.size() > 1 && rng.bernoulli(v.p_swap)) {
      const std::size_t a = rng.below(code.size());
      std::size_t b = rng.below(code.size() - 1);
      if (b >= a) ++b;
      std::swap(code[a], code[b]);
      changed = true;
    }
    if (changed) break;
  }
  return Program(std::move(code), p.registers(), p.inputs());
}

}  // namespace testbed::lgp
