#include "trajectory/keepaway.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::keepaway {
namespace {

KeepawayTrajectory recorded(double visible_angle = 360.0) {
  Params params;
  params.vision.visible_angle = visible_angle;
  KeepawayEpisode e(params);
  KeepawayTrajectory t;
  e.record_to(&t);
  Rng policy(1);
  e.reset({}, Rng::stream(5, {0}));
  while (!e.done())
    e.step(baseline_action(Baseline::hand_coded, e.observation(), e.params(), policy));
  t.policy = "hand-coded";
  return t;
}

TEST(KeepawayTrajectory, OneFramePerCycleAndAJsonRoundTrip) {
  const KeepawayTrajectory t = recorded();
  ASSERT_FALSE(t.frames.empty());
  EXPECT_EQ(t.frames.size(), static_cast<std::size_t>(std::lround(t.duration_s * 10)) + 1);
  EXPECT_TRUE(t.end_cause == "out" || t.end_cause == "taken");
  bool any_kick = false;
  for (const auto& f : t.frames) any_kick = any_kick || !f.kickers.empty();
  EXPECT_TRUE(any_kick);
  const KeepawayTrajectory back = keepaway_trajectory_from_json(to_json(t), "t.json");
  EXPECT_EQ(to_json(back), to_json(t));
}

TEST(KeepawayTrajectory, RestrictedVisionRecordsTheConeAndEveryNeck) {
  const KeepawayTrajectory t = recorded(90.0);
  EXPECT_DOUBLE_EQ(t.view_cone_deg, 90.0);
  EXPECT_DOUBLE_EQ(t.visible_distance, 3.0);
  bool any_neck = false;
  for (const auto& f : t.frames)
    for (const PlayerPose& p : f.players) any_neck = any_neck || p.neck != 0.0;
  EXPECT_TRUE(any_neck);  // the framework's players turn their necks under restricted vision
  const Json j = to_json(t);
  EXPECT_EQ(j["frames"][0]["players"][0].size(), 4u);
  const KeepawayTrajectory back = keepaway_trajectory_from_json(j, "t.json");
  EXPECT_EQ(to_json(back), j);
  // The benchmark's 360-degree files keep their form: no cone, no necks.
  const Json full = to_json(recorded());
  EXPECT_FALSE(full.contains("view_cone_deg"));
  EXPECT_EQ(full["frames"][0]["players"][0].size(), 3u);
  // A file with a cone whose poses lack the neck is refused, naming the form.
  Json bad = j;
  bad["frames"][0]["players"][0] = {0.0, 0.0, 0.0};
  try {
    keepaway_trajectory_from_json(bad, "t.json");
    ADD_FAILURE() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("[x, y, angle, neck]"), std::string::npos) << e.what();
  }
}

TEST(KeepawayTrajectory, MalformedFilesAreRejected) {
  const Json good = to_json(recorded());
  auto error = [](const Json& j) {
    try {
      keepaway_trajectory_from_json(j, "t.json");
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(good), "");
  Json j = good;
  j["keepers"] = 1;
  EXPECT_NE(error(j).find("'keepers'"), std::string::npos);
  j = good;
  j["frames"][0]["players"].erase(0);
  EXPECT_NE(error(j).find("'players'"), std::string::npos);
  j = good;
  j["frames"][1]["cycle"] = 7;
  EXPECT_NE(error(j).find("count up"), std::string::npos);
  j = good;
  j["frames"][0]["ball"] = {1.0};
  EXPECT_NE(error(j).find("'ball'"), std::string::npos);
  j = good;
  j["task"] = "acrobot";
  EXPECT_NE(error(j).find("'task'"), std::string::npos);
}

}  // namespace
}  // namespace testbed::keepaway
