#include "trajectory/acrobot.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "trajectory/file.hpp"

namespace testbed::acrobot {
namespace {

AcrobotTrajectory sample() {
  AcrobotTrajectory t;
  t.case_id = 2;
  t.engine = "ode";
  t.policy = "pump";
  t.decision_interval_s = 0.05;
  t.decisions = 2;
  t.reached = false;
  t.frames = {{0.0, 0.1, 0.2, 0.3, 0.4, -1.0},
              {0.05, 0.11, 0.21, 0.31, 0.41, 1.0},
              {0.1, 0.12, 0.22, 0.32, 0.42, 0.0}};
  return t;
}

std::string load_error(Json doc) {
  try {
    acrobot_trajectory_from_json(doc, "traj.json");
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(AcrobotTrajectory, JsonRoundTripIsExact) {
  const AcrobotTrajectory t = sample();
  const auto path = std::filesystem::temp_directory_path() / "testbed_traj_test.json";
  trajectory::save(path, t);
  const AcrobotTrajectory back = trajectory::load(path, acrobot_trajectory_from_json);
  std::filesystem::remove(path);
  EXPECT_EQ(back.case_id, 2);
  EXPECT_EQ(back.engine, "ode");
  EXPECT_EQ(back.policy, "pump");
  ASSERT_EQ(back.frames.size(), 3u);
  EXPECT_EQ(back.frames[1].theta1, t.frames[1].theta1);
  EXPECT_EQ(back.frames[2].t, t.frames[2].t);
  EXPECT_EQ(back.frames[0].torque, -1.0);
}

TEST(AcrobotTrajectory, MalformedFilesAreRejectedWithTheReason) {
  const Json good = to_json(sample());
  EXPECT_EQ(load_error(good), "");

  Json j = good;
  j["version"] = 99;
  EXPECT_NE(load_error(j).find("'version'"), std::string::npos);
  j = good;
  j.erase("frames");
  EXPECT_NE(load_error(j).find("missing key 'frames'"), std::string::npos);
  j = good;
  j["frames"].erase(0);
  EXPECT_NE(load_error(j).find("decisions + 1"), std::string::npos);
  j = good;
  j["frames"][1][1] = "x";
  EXPECT_NE(load_error(j).find("frame 1"), std::string::npos);
  j = good;
  j["frames"][2][0] = 0.01;
  EXPECT_NE(load_error(j).find("times must increase"), std::string::npos);
  j = good;
  j["frames"][0][5] = 0.5;
  EXPECT_NE(load_error(j).find("torque"), std::string::npos);
  j = good;
  j["l1"] = -1.0;
  EXPECT_NE(load_error(j).find("'l1'"), std::string::npos);
  j = good;
  j["task"] = "keepaway";
  EXPECT_NE(load_error(j).find("'task'"), std::string::npos);
  EXPECT_NE(load_error(Json::array()).find("object"), std::string::npos);
}

}  // namespace
}  // namespace testbed::acrobot
