#include "sims/acrobot/dynamics.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "sims/acrobot/crossval_checks.hpp"

namespace testbed::acrobot {
namespace {

Model with_lc(double lc) {
  Model m;
  m.lc1 = m.lc2 = lc;
  return m;
}

TEST(AcrobotDynamics, MassMatrixMatchesSpecTable) {
  // specs/acrobot.md section 2: M at theta2 = 0.
  const Eigen::Matrix2d a = mass_matrix(with_lc(0.5), 0.0);
  EXPECT_DOUBLE_EQ(a(0, 0), 4.5);
  EXPECT_DOUBLE_EQ(a(0, 1), 1.75);
  EXPECT_DOUBLE_EQ(a(1, 0), 1.75);
  EXPECT_DOUBLE_EQ(a(1, 1), 1.25);
  const Eigen::Matrix2d b = mass_matrix(with_lc(1.0), 0.0);
  EXPECT_DOUBLE_EQ(b(0, 0), 7.0);
  EXPECT_DOUBLE_EQ(b(0, 1), 3.0);
  EXPECT_DOUBLE_EQ(b(1, 1), 2.0);
}

TEST(AcrobotDynamics, MassMatrixFormEqualsBookClosedForm) {
  // Both are the same equations; only rounding may differ. 1e-12 relative is ~4500 ulp of
  // the largest acceleration: generous for two short formulas.
  EXPECT_LE(xv::mass_matrix_vs_book_error(2000), 1e-12);
}

TEST(AcrobotDynamics, EnergyAtHangingAndGoalThreshold) {
  // Spec section 1 and 2: E hanging = -19.6 J (lc 0.5) and -29.4 J (lc 1.0).
  EXPECT_NEAR(energy(with_lc(0.5), State{}), -19.6, 1e-12);
  EXPECT_NEAR(energy(with_lc(1.0), State{}), -29.4, 1e-12);
  // Cheapest goal configuration: link 1 horizontal, link 2 vertical: potential 4.9 J.
  EXPECT_NEAR(energy(with_lc(0.5), State{kPi / 2, kPi / 2, 0, 0}), 4.9, 1e-12);
}

TEST(AcrobotDynamics, GoalIsTipMoreThanOneLinkAboveHands) {
  const Model m;
  EXPECT_FALSE(goal_reached(m, State{}));
  EXPECT_NEAR(tip_height(m, State{}), -2.0, 1e-15);
  EXPECT_TRUE(goal_reached(m, State{kPi, 0, 0, 0}));          // upright: tip 2 m up
  EXPECT_FALSE(goal_reached(m, State{kPi / 2, kPi / 2, 0, 0}));  // tip exactly at 1 m: not above
  // Link 1 0.1 rad above horizontal, link 2 vertical: tip at 1 + sin(0.1) m.
  EXPECT_NEAR(tip_height(m, State{kPi / 2 + 0.1, kPi / 2 - 0.1, 0, 0}), 1.0 + std::sin(0.1), 1e-15);
  EXPECT_TRUE(goal_reached(m, State{kPi / 2 + 0.1, kPi / 2 - 0.1, 0, 0}));
  EXPECT_FALSE(goal_reached(m, State{kPi / 2 - 0.1, kPi / 2 + 0.1, 0, 0}));
}

TEST(AcrobotDynamics, TorqueActsOnTheElbowOnly) {
  // Generalised force (0, tau): with the mass matrix M, M * (a(tau) - a(0)) = (0, tau).
  const Model m;
  const State s{0.3, -0.7, 1.0, -2.0};
  const Eigen::Vector2d delta = accelerations(m, s, 1.0) - accelerations(m, s, 0.0);
  const Eigen::Vector2d force = mass_matrix(m, s.theta2) * delta;
  EXPECT_NEAR(force[0], 0.0, 1e-14);
  EXPECT_NEAR(force[1], 1.0, 1e-14);
}

TEST(AcrobotDynamics, LinearisedPeriodsMatchSpec) {
  // Spec section 2: 3.3367 s, 2.2316 s (lc 0.5); 3.1735 s, 2.0071 s (lc 1.0); the spec
  // prints 4-5 significant digits, hence 1e-4 s.
  const auto a = xv::linearised_periods(with_lc(0.5));
  EXPECT_NEAR(a[0], 3.3367, 1e-4);
  EXPECT_NEAR(a[1], 2.2316, 1e-4);
  const auto b = xv::linearised_periods(with_lc(1.0));
  EXPECT_NEAR(b[0], 3.1735, 1e-4);
  EXPECT_NEAR(b[1], 2.0071, 1e-4);
}

TEST(AcrobotDynamics, ClampRatesOnlyWhenEnabled) {
  Model m;
  const State fast{0, 0, 100.0, -100.0};
  const State c = clamp_rates(m, fast);
  EXPECT_DOUBLE_EQ(c.dtheta1, 4 * kPi);
  EXPECT_DOUBLE_EQ(c.dtheta2, -9 * kPi);
  m.velocity_limits = false;
  EXPECT_DOUBLE_EQ(clamp_rates(m, fast).dtheta1, 100.0);
}

TEST(AcrobotState, SeedConventionConversion) {
  // Spec section 3: seed hanging is 1.5 pi; its straight-up is 0.5 pi.
  EXPECT_DOUBLE_EQ(theta1_from_seed(1.5 * kPi), 0.0);
  EXPECT_NEAR(theta1_from_seed(0.5 * kPi), kPi, 1e-15);
  EXPECT_NEAR(theta1_from_seed(kPi), -kPi / 2, 1e-15);
}

TEST(AcrobotState, WrapIsHalfOpenAtMinusPi) {
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.25), -0.25, 0);
}

}  // namespace
}  // namespace testbed::acrobot
