// The cross-validation suite of specs/acrobot.md section 8, asserted check by check. The
// bounds and their sources live with the checks (sims/acrobot/crossval.cpp), so the
// command `testbed crossval acrobot` and these tests judge by the same numbers.
#include "sims/acrobot/crossval.hpp"

#include <gtest/gtest.h>

namespace testbed::acrobot {
namespace {

void expect_all_pass(const std::vector<Check>& checks, std::size_t expected_count) {
  EXPECT_EQ(checks.size(), expected_count);
  for (const Check& c : checks) {
    EXPECT_TRUE(c.pass()) << c.name << " = " << c.value << ", bound " << c.bound_text()
                          << " (" << c.source << ") " << c.detail;
  }
}

TEST(AcrobotCrossval, Equations) { expect_all_pass(equation_checks(), 3); }
TEST(AcrobotCrossval, HangingIsAnEquilibriumInBoth) { expect_all_pass(equilibrium_checks(), 2); }
TEST(AcrobotCrossval, OdeStateRoundTripAndEnergy) { expect_all_pass(ode_state_checks(), 2); }
TEST(AcrobotCrossval, EnergyConservationAndBalance) { expect_all_pass(energy_checks(), 8); }
TEST(AcrobotCrossval, ShortHorizonPointwiseAgreement) { expect_all_pass(pointwise_checks(), 9); }
TEST(AcrobotCrossval, SmallOscillationPeriods) { expect_all_pass(period_checks(), 6); }

TEST(AcrobotCrossval, TimeToGoalEnsembleAndDiscrimination) {
  const std::vector<Check> checks = ensemble_checks();
  expect_all_pass(checks, 13);
  // The discriminating check passes only because its comparison fails: ODE at 0.05 s
  // solves far fewer generalisation starts than RK4 (spec: 28 vs 92).
  const Check& d = checks.back();
  EXPECT_EQ(d.name, "discriminates");
  EXPECT_GE(d.value, 1.0);
}

TEST(AcrobotCrossval, CheckOperators) {
  Check c{"x", 1.0, Check::Op::at_most, 1.0, 0.0, "", ""};
  EXPECT_TRUE(c.pass());
  c.value = 1.0000001;
  EXPECT_FALSE(c.pass());
  c.op = Check::Op::within;
  c.bound = 0.5;
  c.bound_hi = 2.0;
  EXPECT_TRUE(c.pass());
  c.value = std::nan("");
  EXPECT_FALSE(c.pass()) << "a NaN statistic must never pass";
  c = Check{"y", 1.0, Check::Op::exceeds, 1.0, 0.0, "", ""};
  EXPECT_FALSE(c.pass());
}

}  // namespace
}  // namespace testbed::acrobot
