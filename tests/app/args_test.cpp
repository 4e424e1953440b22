#include "app/args.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace testbed::cli {
namespace {

std::string usage_error(ArgParser& p, std::vector<std::string> args) {
  try {
    p.parse(args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(ArgParser, ParsesFlagsOptionsAndPositionals) {
  ArgParser p("testbed x", "summary");
  bool json = false;
  std::vector<std::string> sets;
  std::string pos;
  p.flag("--json", "json", &json);
  p.option("--set", "K=V", "set", [&](const std::string& v) { sets.push_back(v); });
  p.positional("WHAT", "what", &pos, true);
  const std::vector<std::string> args{"thing", "--set", "a=1", "--json", "--set=b=2"};
  EXPECT_TRUE(p.parse(args));
  EXPECT_TRUE(json);
  EXPECT_EQ(pos, "thing");
  EXPECT_EQ(sets, (std::vector<std::string>{"a=1", "b=2"}));
}

TEST(ArgParser, ErrorsNameCommandAndFlag) {
  ArgParser p("testbed x", "summary");
  bool f = false;
  std::string pos;
  p.flag("--json", "json", &f);
  p.option("--n", "N", "n", [](const std::string&) {});
  p.positional("WHAT", "what", &pos, true);
  EXPECT_NE(usage_error(p, {"a", "--nope"}).find("testbed x: unknown flag '--nope'"),
            std::string::npos);
  EXPECT_NE(usage_error(p, {"a", "--n"}).find("needs a value N"), std::string::npos);
  EXPECT_NE(usage_error(p, {"a", "--json=1"}).find("takes no value"), std::string::npos);
  EXPECT_NE(usage_error(p, {}).find("missing argument WHAT"), std::string::npos);
  EXPECT_NE(usage_error(p, {"a", "b"}).find("unexpected argument 'b'"), std::string::npos);
}

TEST(ArgParser, HelpStopsParsing) {
  ArgParser p("testbed x", "summary");
  std::string pos;
  p.positional("WHAT", "what", &pos, true);
  const std::vector<std::string> args{"--help"};
  testing::internal::CaptureStdout();
  EXPECT_FALSE(p.parse(args));
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("usage: testbed x WHAT"), std::string::npos);
}

TEST(ArgValues, NumbersMustBeFiniteAndInRange) {
  EXPECT_DOUBLE_EQ(parse_finite("--theta1", "-1.5"), -1.5);
  EXPECT_THROW(parse_finite("--theta1", "nan"), UsageError);
  EXPECT_THROW(parse_finite("--theta1", "inf"), UsageError);
  EXPECT_THROW(parse_finite("--theta1", "1.0x"), UsageError);
  EXPECT_THROW(parse_finite("--theta1", ""), UsageError);
  EXPECT_EQ(parse_integer("--n", "7", 1, 10), 7);
  EXPECT_THROW(parse_integer("--n", "11", 1, 10), UsageError);
  EXPECT_THROW(parse_integer("--n", "7.5", 1, 10), UsageError);
  EXPECT_EQ(parse_seed("--seed", "18446744073709551615"), 18446744073709551615ull);
  EXPECT_THROW(parse_seed("--seed", "-1"), UsageError);
}

}  // namespace
}  // namespace testbed::cli
