#include "core/config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"

namespace testbed {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, ReadsTypedValuesWithDefaults) {
  Config c =
      Config::parse("[acrobot]\ncase = 2\nlc = 1\nengine = \"rk4\"\nlimits = false\n", "t.toml");
  ConfigReader r(c);
  EXPECT_EQ(r.integer("acrobot.case", 1, 1, 2), 2);
  EXPECT_DOUBLE_EQ(r.real("acrobot.lc", 0.5, 0.0, 1.0), 1.0);  // TOML integer accepted as real
  EXPECT_EQ(r.choice("acrobot.engine", "ode", {"ode", "rk4"}), "rk4");
  EXPECT_FALSE(r.boolean("acrobot.limits", true));
  EXPECT_EQ(r.integer("acrobot.max", 1000, 1, 5000), 1000);
  EXPECT_NO_THROW(r.finish());
}

TEST(Config, UnknownKeyNamesFileLineAndKnownKeys) {
  Config c = Config::parse("[acrobot]\ncase = 1\ncsae = 2\n", "exp.toml");
  ConfigReader r(c);
  r.integer("acrobot.case", 1, 1, 2);
  const std::string msg = error_of([&] { r.finish(); });
  EXPECT_NE(msg.find("exp.toml:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'acrobot.csae'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("acrobot.case"), std::string::npos) << msg;
}

TEST(Config, OutOfRangeNamesSourceKeyAndRange) {
  Config c = Config::parse("[acrobot]\ncase = 3\n", "exp.toml");
  ConfigReader r(c);
  const std::string msg = error_of([&] { r.integer("acrobot.case", 1, 1, 2); });
  EXPECT_NE(msg.find("exp.toml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'acrobot.case'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("from 1 to 2"), std::string::npos) << msg;
}

TEST(Config, WrongTypesAndNonFiniteAreRejected) {
  Config c = Config::parse("a = \"x\"\nb = 1.5\nc = nan\nd = \"maybe\"\ne = 1\n", "t.toml");
  ConfigReader r(c);
  EXPECT_NE(error_of([&] { r.real("a", 0, 0, 1); }).find("finite number"), std::string::npos);
  EXPECT_NE(error_of([&] { r.integer("b", 0, 0, 10); }).find("integer"), std::string::npos);
  EXPECT_NE(error_of([&] { r.real("c", 0, -1e9, 1e9); }).find("finite"), std::string::npos);
  EXPECT_NE(error_of([&] {
              r.choice("d", "yes", {"yes", "no"});
            }).find("\"yes\", \"no\""),
            std::string::npos);
  EXPECT_NE(error_of([&] { r.boolean("e", true); }).find("true or false"), std::string::npos);
}

TEST(Config, SetOverridesFileAndParsesTomlOrBareString) {
  Config c = Config::parse("[acrobot]\ncase = 1\n", "t.toml");
  c.set("acrobot.case=2");
  c.set("acrobot.engine=rk4");  // bare word: a string
  c.set("acrobot.lc=0.75");
  c.set("acrobot.name=\"quoted\"");
  c.set("sizes=[15, 25]");
  ConfigReader r(c);
  EXPECT_EQ(r.integer("acrobot.case", 1, 1, 2), 2);
  EXPECT_EQ(r.choice("acrobot.engine", "ode", {"ode", "rk4"}), "rk4");
  EXPECT_DOUBLE_EQ(r.real("acrobot.lc", 0.5, 0, 1), 0.75);
  EXPECT_EQ(r.choice("acrobot.name", "", {"quoted"}), "quoted");
  EXPECT_EQ(r.reals("sizes", {}, 5, 100, 1), (std::vector<double>{15, 25}));
  EXPECT_NO_THROW(r.finish());
}

TEST(Config, SetErrorsNameTheAssignment) {
  Config c;
  EXPECT_NE(error_of([&] { c.set("novalue"); }).find("expected key=value"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set("bad key=1"); }).find("may hold only"), std::string::npos);
  c.set("acrobot.case=9");
  ConfigReader r(c);
  const std::string msg = error_of([&] { r.integer("acrobot.case", 1, 1, 2); });
  EXPECT_NE(msg.find("--set acrobot.case=9"), std::string::npos) << msg;
  Config d;
  d.set("acrobot.engine=foo", "--engine foo");
  ConfigReader rd(d);
  EXPECT_NE(error_of([&] {
              rd.choice("acrobot.engine", "ode", {"ode", "rk4"});
            }).find("--engine foo"),
            std::string::npos);
}

TEST(Config, SyntaxErrorNamesFileAndLine) {
  const std::string msg = error_of([] { Config::parse("[acrobot]\ncase = = 1\n", "broken.toml"); });
  EXPECT_NE(msg.find("broken.toml:2"), std::string::npos) << msg;
}

TEST(Config, MissingFileIsAnError) {
  const std::string msg = error_of([] { Config::load("/nonexistent/x.toml"); });
  EXPECT_NE(msg.find("/nonexistent/x.toml"), std::string::npos) << msg;
}

TEST(Config, LoadsFile) {
  const auto path = std::filesystem::temp_directory_path() / "testbed_config_test.toml";
  std::ofstream(path) << "[acrobot]\ncase = 2\n";
  Config c = Config::load(path);
  ConfigReader r(c);
  EXPECT_EQ(r.integer("acrobot.case", 1, 1, 2), 2);
  std::filesystem::remove(path);
}

TEST(Config, ResolvedTomlHoldsWhatWasRead) {
  Config c = Config::parse("[acrobot]\ncase = 2\n", "t.toml");
  ConfigReader r(c);
  r.integer("acrobot.case", 1, 1, 2);
  r.real("acrobot.lc", 0.5, 0, 1);
  r.choice("acrobot.engine", "ode", {"ode", "rk4"});
  Config back = Config::parse(r.resolved_toml(), "resolved");
  ConfigReader r2(back);
  EXPECT_EQ(r2.integer("acrobot.case", 1, 1, 2), 2);
  EXPECT_DOUBLE_EQ(r2.real("acrobot.lc", 0, 0, 1), 0.5);
  EXPECT_EQ(r2.choice("acrobot.engine", "", {"ode", "rk4"}), "ode");
  EXPECT_NO_THROW(r2.finish());
}

}  // namespace
}  // namespace testbed
