#include "trajectory/doublepole.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "trajectory/file.hpp"

namespace testbed::doublepole {
namespace {

DoublePoleTrajectory sample() {
  DoublePoleTrajectory t;
  t.engine = "ode";
  t.policy = "champion.json";
  t.velocities = false;
  t.decisions = 2;
  t.balanced = true;
  t.frames = {{0.0, 0.0, 0.07, 0.0, -10.0},
              {0.02, 0.001, 0.071, -0.002, 3.2},
              {0.04, 0.002, 0.072, -0.004, 0.0}};
  return t;
}

std::string load_error(const Json& doc) {
  try {
    doublepole_trajectory_from_json(doc, "traj.json");
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(DoublePoleTrajectory, JsonRoundTripIsExact) {
  const DoublePoleTrajectory t = sample();
  const auto path = std::filesystem::temp_directory_path() / "testbed_dp_traj_test.json";
  trajectory::save(path, t);
  const DoublePoleTrajectory back = trajectory::load(path, doublepole_trajectory_from_json);
  std::filesystem::remove(path);
  EXPECT_EQ(back.engine, "ode");
  EXPECT_EQ(back.policy, "champion.json");
  EXPECT_FALSE(back.velocities);
  EXPECT_TRUE(back.balanced);
  EXPECT_EQ(back.pole2_half, t.pole2_half);
  EXPECT_EQ(back.decision_interval_s, t.decision_interval_s);
  ASSERT_EQ(back.frames.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.frames[i].t, t.frames[i].t);
    EXPECT_EQ(back.frames[i].x, t.frames[i].x);
    EXPECT_EQ(back.frames[i].theta1, t.frames[i].theta1);
    EXPECT_EQ(back.frames[i].theta2, t.frames[i].theta2);
    EXPECT_EQ(back.frames[i].force, t.frames[i].force);
  }
}

TEST(DoublePoleTrajectory, MalformedFilesAreRejectedWithTheReason) {
  const Json good = to_json(sample());
  EXPECT_EQ(load_error(good), "");
  EXPECT_EQ(good["task_id"], "doublepole-v1");
  const struct {
    const char* what;
    Json (*damage)(Json);
    const char* message;
  } cases[] = {
      {"version", [](Json j) { return j["version"] = 99, j; }, "'version'"},
      {"task", [](Json j) { return j["task"] = "acrobot", j; }, "'task'"},
      {"no frames", [](Json j) { return j.erase("frames"), j; }, "missing key 'frames'"},
      {"a frame short", [](Json j) { return j["frames"].erase(0), j; }, "decisions + 1"},
      {"a word", [](Json j) { return j["frames"][1][1] = "x", j; }, "frame 1: 'x'"},
      {"time back", [](Json j) { return j["frames"][2][0] = 0.01, j; }, "times must increase"},
      {"push", [](Json j) { return j["frames"][0][4] = 10.5, j; }, "force"},
      {"columns", [](Json j) { return j["columns"] = Json::array({"t"}), j; }, "'columns'"},
      {"pole", [](Json j) { return j["pole1_half_m"] = -1.0, j; }, "'pole1_half_m'"},
      {"velocities", [](Json j) { return j["velocities"] = 1, j; }, "'velocities'"},
      {"decisions", [](Json j) { return j["decisions"] = -1, j; }, "'decisions'"},
  };
  for (const auto& c : cases)
    EXPECT_NE(load_error(c.damage(good)).find(c.message), std::string::npos) << c.what;
  EXPECT_NE(load_error(Json::array()).find("object"), std::string::npos);
}

}  // namespace
}  // namespace testbed::doublepole
