#include "core/json_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/nesting.hpp"

namespace testbed {
namespace {

TEST(JsonFile, CheckFormatAcceptsKnownVersions) {
  EXPECT_EQ(check_format(Json{{"format", "x"}, {"version", 1}}, "x", 2, "f"), 1);
  EXPECT_EQ(check_format(Json{{"format", "x"}, {"version", 2}}, "x", 2, "f"), 2);
}

TEST(JsonFile, CheckFormatRejectsOthers) {
  EXPECT_THROW(check_format(Json::array(), "x", 1, "f"), FileError);
  EXPECT_THROW(check_format(Json{{"format", "y"}, {"version", 1}}, "x", 1, "f"), FileError);
  EXPECT_THROW(check_format(Json{{"format", "x"}, {"version", 3}}, "x", 2, "f"), FileError);
  EXPECT_THROW(check_format(Json{{"format", "x"}, {"version", "1"}}, "x", 2, "f"), FileError);
  EXPECT_THROW(check_format(Json{{"format", "x"}}, "x", 2, "f"), FileError);
  // Integers past 32 bits were read modulo 2^32 (4294967297 as 1; issue 16).
  EXPECT_THROW(check_format(Json::parse(R"({"format": "x", "version": 4294967297})"), "x", 2, "f"),
               FileError);
  EXPECT_THROW(
      check_format(Json::parse(R"({"format": "x", "version": 18446744073709551615})"), "x", 2, "f"),
      FileError);
}

TEST(JsonFile, ReadersAcceptOnlyBoundedRegularFiles) {
  // /dev/zero grew without bound, a FIFO blocked, and 1e999 escaped as an internal
  // error (issue 16): each is now a FileError naming the file.
  const auto message = [](const std::filesystem::path& p) {
    try {
      read_json_file(p);
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("/dev/zero").find("'/dev/zero': not a regular file"), std::string::npos);
  const auto dir =
      std::filesystem::temp_directory_path() / ("json-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(message(fifo).find("not a regular file"), std::string::npos);
  const auto huge = dir / "huge.json";
  std::ofstream(huge) << R"({"x": 1e999})";
  EXPECT_NE(message(huge).find("huge.json' is not valid JSON"), std::string::npos);
  EXPECT_NE(message(dir / "none.json").find("no such file"), std::string::npos);
  EXPECT_THROW(read_file(huge, 4), FileError);  // over the size cap
  std::filesystem::remove_all(dir);
}

TEST(JsonFile, IntegersOutOfRangeAreRejectedNotWrapped) {
  EXPECT_EQ(json_integer(Json::parse("7"), "f", "n", 0, 10), 7);
  EXPECT_THROW(json_integer(Json::parse("18446744073709551615"), "f", "n", -5, 10), FileError);
  EXPECT_THROW(json_integer(Json::parse("4294967297"), "f", "n", 0, 10), FileError);
  EXPECT_EQ(json_integer(Json::parse("4294967297"), "f", "n", 0, 5000000000L), 4294967297L);
  EXPECT_THROW(json_integer(Json::parse("-3"), "f", "n", 0, 10), FileError);
}

TEST(JsonFile, RoundTripAndSyntaxErrors) {
  const auto p = std::filesystem::temp_directory_path() / "testbed_json_file_test.json";
  const Json doc{{"a", 0.1}, {"b", {1, 2, 3}}};
  write_json_file(p, doc);
  EXPECT_EQ(read_json_file(p), doc);  // doubles survive the round trip exactly
  write_file_atomic(p, "{\"a\": ");
  try {
    read_json_file(p);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
  }
  std::filesystem::remove(p);
}

TEST(JsonFile, ProvenanceHasNoRunVaryingFields) {
  const Json p = provenance();
  EXPECT_TRUE(p.contains("git_commit"));
  EXPECT_TRUE(p.contains("build_type"));
  EXPECT_TRUE(p.contains("testbed_version"));
  EXPECT_EQ(p.size(), 3u);
}

}  // namespace
}  // namespace testbed

namespace testbed {
namespace {

TEST(Nesting, DeepJsonAndTomlAreRefusedBeforeTheParsersRecurse) {
  // 200 000 nested arrays and a 30 000-part dotted key overflowed the stack (issue 16).
  const std::string deep_json =
      "{\"a\": " + std::string(200000, '[') + std::string(200000, ']') + "}";
  EXPECT_EQ(json_too_deep(deep_json), 1);
  EXPECT_EQ(json_too_deep("{\"a\": [[1], {\"b\": \"[[[[\"}]}"),
            0);  // brackets in strings don't count
  EXPECT_EQ(json_too_deep("[[[]]]", 2), 1);
  std::string key = "x";
  for (int i = 0; i < 30000; ++i) key += ".x";
  EXPECT_EQ(toml_too_deep("[train]\nseed = 1\n" + key + " = 1\n"), 3);
  EXPECT_EQ(toml_too_deep("[a.b.c]\nv = [[1, 2], [3]] # [[[[\ns = \"a.b.c.d\"\n"), 0);
  EXPECT_EQ(toml_too_deep("v = [[[1]]]\n", 2), 1);
  EXPECT_THROW(Config::parse(key + " = 1\n", "t"), ConfigError);
}

}  // namespace
}  // namespace testbed
