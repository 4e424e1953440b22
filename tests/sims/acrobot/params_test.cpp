#include "sims/acrobot/params.hpp"

#include <gtest/gtest.h>

#include "core/config.hpp"
#include "core/error.hpp"

namespace testbed::acrobot {
namespace {

TEST(AcrobotParams, CasesFixTheTiming) {
  const Params c1 = Params::for_case(1);
  EXPECT_DOUBLE_EQ(c1.decision_interval_s, 0.2);
  EXPECT_EQ(c1.steps_per_decision, 4);
  EXPECT_DOUBLE_EQ(c1.integration_step_s(), 0.05);
  EXPECT_EQ(c1.ode_substeps, 10);  // spec section 6: 10 ODE substeps per 0.05 s step
  const Params c2 = Params::for_case(2);
  EXPECT_DOUBLE_EQ(c2.decision_interval_s, 0.05);
  EXPECT_EQ(c2.steps_per_decision, 10);
  EXPECT_NEAR(c2.integration_step_s(), 0.005, 1e-18);
  EXPECT_EQ(c2.ode_substeps, 1);
  EXPECT_EQ(c1.max_decisions, 1000);
  EXPECT_DOUBLE_EQ(c1.model.lc1, 0.5);
  EXPECT_TRUE(c1.model.velocity_limits);
}

TEST(AcrobotParams, CoarseOdeStepWarns) {
  Params p = Params::for_case(1);
  EXPECT_FALSE(p.coarse_ode_warning().has_value());
  p.ode_substeps = 1;
  ASSERT_TRUE(p.coarse_ode_warning().has_value());
  EXPECT_NE(p.coarse_ode_warning()->find("0.05"), std::string::npos);
  p.engine = EngineKind::rk4;
  EXPECT_FALSE(p.coarse_ode_warning().has_value());
}

TEST(AcrobotParams, ReadFromConfig) {
  Config c = Config::parse("[acrobot]\ncase = 2\nengine = \"rk4\"\nlc = 1.0\nvelocity_limits = false\n",
                           "t.toml");
  c.set("acrobot.max_decisions=400");
  ConfigReader r(c);
  const Params p = read_params(r);
  r.finish();
  EXPECT_EQ(p.case_id, 2);
  EXPECT_EQ(p.engine, EngineKind::rk4);
  EXPECT_DOUBLE_EQ(p.model.lc1, 1.0);
  EXPECT_DOUBLE_EQ(p.model.lc2, 1.0);
  EXPECT_FALSE(p.model.velocity_limits);
  EXPECT_EQ(p.max_decisions, 400);
  EXPECT_DOUBLE_EQ(p.decision_interval_s, 0.05);
}

TEST(AcrobotParams, ConfigDefaultsAreTheSpecsAndBadValuesFail) {
  Config empty;
  ConfigReader r(empty);
  const Params p = read_params(r);
  EXPECT_EQ(p.case_id, 1);
  EXPECT_EQ(p.engine, EngineKind::ode);
  EXPECT_EQ(p.ode_substeps, 10);
  for (const char* bad : {"acrobot.case=3", "acrobot.engine=bullet", "acrobot.lc=0", "acrobot.lc=inf",
                          "acrobot.ode_substeps=0", "acrobot.max_decisions=-1"}) {
    Config c;
    c.set(bad);
    ConfigReader rb(c);
    EXPECT_THROW(read_params(rb), ConfigError) << bad;
  }
}

}  // namespace
}  // namespace testbed::acrobot
