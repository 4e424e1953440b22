#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "sims/acrobot/crossval_checks.hpp"
#include "sims/acrobot/dynamics.hpp"
#include "sims/acrobot/engine.hpp"
#include "sims/acrobot/ode_engine.hpp"

namespace testbed::acrobot {
namespace {

TEST(AcrobotEngines, SetStateRoundTripsInBoth) {
  for (EngineKind kind : {EngineKind::ode, EngineKind::rk4}) {
    auto e = make_engine(Params::for_case(1, kind));
    const State s{2.5, -1.0, 3.0, -7.0};
    e->set_state(s);
    const State r = e->state();
    // Spec section 6: round trip measured < 1e-15; 1e-12 leaves room for libm variants.
    EXPECT_NEAR(r.theta1, s.theta1, 1e-12) << engine_name(kind);
    EXPECT_NEAR(r.theta2, s.theta2, 1e-12) << engine_name(kind);
    EXPECT_NEAR(r.dtheta1, s.dtheta1, 1e-12) << engine_name(kind);
    EXPECT_NEAR(r.dtheta2, s.dtheta2, 1e-12) << engine_name(kind);
  }
}

TEST(AcrobotEngines, VelocityLimitsSaturateIdenticallyInBoth) {
  // A start far beyond both limits: after one integration step both engines report rates
  // exactly at the limits, with the same sign.
  for (EngineKind kind : {EngineKind::ode, EngineKind::rk4}) {
    auto e = make_engine(Params::for_case(2, kind));
    e->set_state(State{0.0, 0.0, 30.0, -60.0});
    e->step(0.0);
    const State s = e->state();
    EXPECT_NEAR(s.dtheta1, 4 * kPi, 1e-9) << engine_name(kind);
    EXPECT_NEAR(s.dtheta2, -9 * kPi, 1e-9) << engine_name(kind);
  }
}

TEST(AcrobotEngines, VelocityLimitsCanBeSwitchedOff) {
  for (EngineKind kind : {EngineKind::ode, EngineKind::rk4}) {
    Params p = Params::for_case(2, kind);
    p.model.velocity_limits = false;
    auto e = make_engine(p);
    e->set_state(State{0.0, 0.0, 30.0, -60.0});
    e->step(0.0);
    EXPECT_GT(std::abs(e->state().dtheta2), 9 * kPi) << engine_name(kind);
  }
}

TEST(AcrobotEngines, OdeBodyEnergyMatchesAnalytic) {
  OdeEngine e(Params::for_case(1));
  const State s{1.0, 2.0, -3.0, 4.0};
  e.set_state(s);
  // Spec section 6: body energy equals E to 1e-14 J; 1e-9 as in section 8.3.
  EXPECT_NEAR(e.body_energy(), energy(Model{}, s), 1e-9);
  EXPECT_LT(e.elbow_drift(), 1e-12);
}

TEST(AcrobotEngines, OdeConstraintDriftIsSmallAtTheValidatedStep) {
  // Spec section 7: hinge anchor drift 2e-3 m at h = 0.005 over 20 s; bound 2x.
  OdeEngine e(Params::for_case(2));
  e.set_state(State{kPi / 2, kPi / 2, 0, 0});
  double worst = 0.0;
  for (int i = 0; i < 4000; ++i) {
    e.step(xv::square_torque(i * 0.005));
    worst = std::max(worst, e.elbow_drift());
  }
  EXPECT_LT(worst, 4e-3);
}

TEST(AcrobotEngines, SameInputsGiveBitIdenticalTrajectories) {
  for (EngineKind kind : {EngineKind::ode, EngineKind::rk4}) {
    auto a = make_engine(Params::for_case(1, kind));
    auto b = make_engine(Params::for_case(1, kind));
    a->set_state(State{1.0, 0.5, 0, 0});
    b->set_state(State{1.0, 0.5, 0, 0});
    for (int i = 0; i < 500; ++i) {
      a->step(i % 3 - 1.0);
      b->step(i % 3 - 1.0);
    }
    EXPECT_EQ(a->state().as_array(), b->state().as_array()) << engine_name(kind);
  }
}

}  // namespace
}  // namespace testbed::acrobot
