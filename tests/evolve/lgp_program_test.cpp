// The linear GP machine of specs/sbb.md section 2.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "evolve/lgp/program.hpp"

namespace testbed::lgp {
namespace {

// r[dst] op= source; `in` selects an input source.
Instruction reg(int op, int dst, int src) { return encode(false, op, dst, src); }
Instruction inp(int op, int dst, int src) { return encode(true, op, dst, src); }

double run(std::vector<Instruction> code, std::vector<double> input, int registers = 8) {
  const Program p(std::move(code), registers, static_cast<int>(input.size()));
  return p.run(input);
}

TEST(LgpProgram, EncodingPacksTheFieldsIntoTwentyThreeBits) {
  const Instruction i = encode(true, div, 5, 0xFFFF);
  EXPECT_EQ(i & ~kInstructionMask, 0u);
  const Decoded d = decode(i);
  EXPECT_TRUE(d.from_input);
  EXPECT_EQ(d.op, div);
  EXPECT_EQ(d.dst, 5);
  EXPECT_EQ(d.src, 0xFFFF);
}

TEST(LgpProgram, EachOperationComputesItsFormula) {
  const std::vector<double> x{2.5, -4.0};
  EXPECT_DOUBLE_EQ(run({inp(add, 0, 0)}, x), 2.5);
  EXPECT_DOUBLE_EQ(run({inp(add, 0, 0), inp(sub, 0, 1)}, x), 6.5);
  EXPECT_DOUBLE_EQ(run({inp(add, 0, 0), inp(mul, 0, 1)}, x), -10.0);
  EXPECT_DOUBLE_EQ(run({inp(add, 0, 0), inp(div, 0, 1)}, x), -0.625);
  EXPECT_DOUBLE_EQ(run({inp(cos, 0, 0)}, x), std::cos(2.5));
  EXPECT_DOUBLE_EQ(run({inp(ln, 0, 1)}, x), std::log(4.0));  // ln |S|
  EXPECT_DOUBLE_EQ(run({inp(exp, 0, 0)}, x), std::exp(2.5));
  // cond: if R[x] < S then R[x] = -R[x].
  EXPECT_DOUBLE_EQ(run({inp(add, 0, 0), inp(cond, 0, 0)}, x), 2.5);  // 2.5 < 2.5 is false
  EXPECT_DOUBLE_EQ(run({inp(add, 0, 1), inp(cond, 0, 0)}, x), 4.0);  // -4 < 2.5: negated
}

TEST(LgpProgram, NonFiniteResultsBecomeZeroAfterEveryInstruction) {
  const std::vector<double> x{0.0, 1000.0};
  // x/0 -> 0, then + 1000: the zeroing happens before the next instruction runs.
  EXPECT_DOUBLE_EQ(run({inp(add, 0, 1), inp(div, 0, 0), inp(add, 0, 1)}, x), 1000.0);
  EXPECT_DOUBLE_EQ(run({inp(ln, 0, 0)}, x), 0.0);   // ln 0 = -inf -> 0
  EXPECT_DOUBLE_EQ(run({inp(exp, 0, 1)}, x), 0.0);  // exp(1000) = inf -> 0
  EXPECT_DOUBLE_EQ(run({reg(div, 0, 0)}, x), 0.0);  // 0/0 -> 0
}

TEST(LgpProgram, RegistersStartAtZeroOnEveryRun) {
  const Program p({inp(add, 0, 0), reg(add, 0, 0)}, 8, 1);  // R0 = 2 x
  EXPECT_DOUBLE_EQ(p.run(std::vector<double>{3.0}), 6.0);
  EXPECT_DOUBLE_EQ(p.run(std::vector<double>{3.0}), 6.0);
}

TEST(LgpProgram, SourcesWrapModuloTheRegisterAndInputCounts) {
  // src 13 with 3 inputs reads input 1; register source 9 with 8 registers reads R1.
  EXPECT_DOUBLE_EQ(run({inp(add, 0, 13)}, {1.0, 7.0, 9.0}), 7.0);
  EXPECT_DOUBLE_EQ(run({inp(add, 1, 1), reg(add, 0, 9)}, {0.0, 5.0}), 5.0);
}

TEST(LgpProgram, IntronsAreInstructionsThatCannotReachR0) {
  const Program p({inp(add, 3, 0),   // 0: feeds only instruction 2
                   inp(add, 4, 0),   // 1: R4 is never read
                   reg(add, 2, 3),   // 2: its R2 is overwritten by 3 before R0 reads it
                   inp(cos, 2, 1),   // 3: unary: writes R2 without reading it
                   reg(add, 0, 2),   // 4: writes R0
                   inp(add, 5, 0)},  // 5: R5 is never read
                  8, 2);
  // Walking back from R0: 4 needs R2; 3 writes R2 with a unary op, so it is effective and
  // R2 leaves the target set; 2 writes R2 that is no longer needed: intron; so is 0.
  EXPECT_TRUE(p.effective(4));
  EXPECT_TRUE(p.effective(3));
  EXPECT_FALSE(p.effective(2));
  EXPECT_FALSE(p.effective(0));
  EXPECT_FALSE(p.effective(1));
  EXPECT_FALSE(p.effective(5));
  EXPECT_EQ(p.effective_size(), 2);
  EXPECT_EQ(p.inputs_read(), 1);
  // Only effective code runs, and the result equals running everything.
  EXPECT_DOUBLE_EQ(p.run(std::vector<double>{0.3, 0.7}), std::cos(0.7));
}

TEST(LgpProgram, RandomProgramsHaveLengthsFromOneToTheMaximum) {
  Rng rng(5);
  int shortest = 100, longest = 0;
  for (int i = 0; i < 2000; ++i) {
    const int n = static_cast<int>(random_program(48, 8, 13, rng).code().size());
    shortest = std::min(shortest, n);
    longest = std::max(longest, n);
  }
  // 2000 uniform draws from 48 values miss an end with probability 2 (47/48)^2000 ~ 1e-18.
  EXPECT_EQ(shortest, 1);
  EXPECT_EQ(longest, 48);
}

TEST(LgpProgram, VariationAlwaysChangesTheProgramAndKeepsItsLengthInBounds) {
  Rng rng(9);
  Program p = random_program(48, 8, 13, rng);
  const Variation v;  // the seeds' 0.5 / 0.5 / 1.0 / 1.0
  for (int i = 0; i < 3000; ++i) {
    const Program q = vary(p, v, rng);
    EXPECT_NE(q.code(), p.code());
    const auto n = static_cast<long>(q.code().size()), m = static_cast<long>(p.code().size());
    EXPECT_LE(std::labs(n - m), 1);  // at most one delete and one add per call
    EXPECT_GE(n, 1);
    EXPECT_LE(n, 48);
    p = q;
  }
}

TEST(LgpProgram, VariationWithOnlyMutationFlipsExactlyOneBit) {
  Rng rng(3);
  const Program p = random_program(48, 8, 13, rng);
  Variation v;
  v.p_delete = v.p_add = v.p_swap = 0.0;
  const Program q = vary(p, v, rng);
  ASSERT_EQ(q.code().size(), p.code().size());
  int flipped = 0;
  for (std::size_t i = 0; i < p.code().size(); ++i)
    flipped += std::popcount(p.code()[i] ^ q.code()[i]);
  EXPECT_EQ(flipped, 1);
}

}  // namespace
}  // namespace testbed::lgp
