#include "evolve/play/rollout.hpp"

#include <gtest/gtest.h>

#include "sims/acrobot/episode.hpp"

namespace testbed {
namespace {

class ConstantPolicy final : public Policy {
 public:
  explicit ConstantPolicy(int a) : a_(a) {}
  std::string name() const override { return "constant"; }
  int act(std::span<const double>) override {
    ++calls;
    return a_;
  }
  int calls = 0;

 private:
  int a_;
};

TEST(Rollout, AsksThePolicyOncePerDecisionUntilDone) {
  acrobot::Params p = acrobot::Params::for_case(1, acrobot::EngineKind::rk4);
  p.max_decisions = 25;
  acrobot::AcrobotEpisode e(p);
  ConstantPolicy zero(1);
  int observed = 0;
  const Outcome o = rollout(e, zero, {}, Rng(0), [&](const Episode&) { ++observed; });
  EXPECT_EQ(zero.calls, 25);
  EXPECT_EQ(observed, 25);
  EXPECT_EQ(o.decisions, 25);
  EXPECT_FALSE(o.success);  // no torque: hangs still
}

TEST(Rollout, RejectsOutOfRangeActions) {
  acrobot::AcrobotEpisode e(acrobot::Params::for_case(1, acrobot::EngineKind::rk4));
  ConstantPolicy bad(7);
  EXPECT_THROW(rollout(e, bad, {}, Rng(0)), std::out_of_range);
}

}  // namespace
}  // namespace testbed
