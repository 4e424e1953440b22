// Drawing recorded frames: what lands on which pixel, and that it lands there every time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <tuple>

#include "core/error.hpp"
#include "render/image.hpp"
#include "render/render.hpp"
#include "render/scenes/acrobot.hpp"
#include "render/scenes/keepaway.hpp"
#include "render/timeline.hpp"

namespace testbed::render {
namespace {

// A hand-built 3v2 frame: every object far from every other, the ball held by keeper 0.
keepaway::KeepawayTrajectory known_keepaway() {
  keepaway::KeepawayTrajectory t;
  t.profile = "v19";
  t.policy = "test";
  t.end_cause = "taken";
  t.duration_s = 0.1;
  for (int i = 0; i < 2; ++i) {
    keepaway::KeepawayFrame f;
    f.cycle = i;
    f.ball_x = -5.0 + 0.5 * i;
    f.ball_y = -4.0;
    f.players = {
        {-6.5, -4.0, 0.0}, {6.0, -6.0, 1.0}, {6.0, 6.0, 2.0}, {-6.0, 6.0, -1.0}, {0.0, 3.0, 3.0}};
    f.holder = 0;
    f.counter = i;
    t.frames.push_back(f);
  }
  return t;
}

// The colour is the palette's exactly at the pixel whose centre is nearest to p (pixel k
// spans [k, k + 1)): shapes are opaque there, their feathered edges are further out.
void expect_colour(const Image& img, Point p, Color c, const char* what) {
  const std::uint8_t* px =
      img.pixel(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
  EXPECT_EQ(px[0], c.r) << what << " at (" << p.x << ", " << p.y << ")";
  EXPECT_EQ(px[1], c.g) << what;
  EXPECT_EQ(px[2], c.b) << what;
  EXPECT_EQ(px[3], 255) << what;
}

TEST(KeepawayScene, DrawsEachObjectInItsColourAtItsPosition) {
  const keepaway::KeepawayTrajectory t = known_keepaway();
  const KeepawayScene scene(t, 1, 640, 480);
  const Image img = render_frame(scene, 0, 640, 480);
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 480);
  ASSERT_EQ(img.rgba.size(), 640u * 480u * 4u);
  const SceneLayout& l = scene.layout();
  const keepaway::KeepawayFrame& f = t.frames[0];
  expect_colour(img, l.to_pixel(f.ball_x, f.ball_y), palette::kBall, "ball");
  for (int i = 0; i < 5; ++i) {
    const keepaway::PlayerPose& p = f.players[static_cast<std::size_t>(i)];
    expect_colour(img, l.to_pixel(p.x, p.y), i < 3 ? palette::kKeeper : palette::kTaker, "player");
  }
  // Grass between the players, the dark background outside the field, the border line.
  expect_colour(img, l.to_pixel(2.0, -1.0), palette::kField, "field");
  expect_colour(img, {5.0, 470.0}, palette::kBackground, "background");
  expect_colour(img, l.to_pixel(0.0, -10.0), palette::kFieldLine, "border");
  // The holder's ring lies outside its disc, in the ring colour.
  const double ring = scene.holder_ring_radius_px();
  const Point holder = l.to_pixel(f.players[0].x, f.players[0].y);
  expect_colour(img, {holder.x, holder.y - ring}, palette::kHolderRing, "holder ring");
}

// Whether the pixel nearest p shows the grass as it is (no cone's veil over it).
bool bare_grass(const Image& img, Point p) {
  const std::uint8_t* px =
      img.pixel(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
  return px[0] == palette::kField.r && px[1] == palette::kField.g && px[2] == palette::kField.b;
}

TEST(KeepawayScene, DrawsViewConesRoundTheHeadWhenVisionIsRestricted) {
  keepaway::KeepawayTrajectory t = known_keepaway();
  t.view_cone_deg = 90.0;
  t.visible_distance = 3.0;
  // Keeper 0 faces +x (body 0); a point 3.5 m away at 45 degrees left is in its cone when
  // its neck is turned 45 degrees left (the cone then spans 0 to 90), not when turned right.
  const auto frame_with_neck = [&](double neck, std::optional<bool> cones) {
    keepaway::KeepawayTrajectory u = t;
    for (keepaway::KeepawayFrame& f : u.frames) f.players[0].neck = neck;
    const KeepawayScene scene(u, 1, 640, 480, cones);
    const SceneLayout& l = scene.layout();
    const Point left = l.to_pixel(-6.5 + 3.5 * std::cos(M_PI / 4), -4.0 + 3.5 * std::sin(M_PI / 4));
    return bare_grass(render_frame(scene, 0, 640, 480), left);
  };
  EXPECT_FALSE(frame_with_neck(M_PI / 4, std::nullopt));  // on by default: restricted
  EXPECT_TRUE(frame_with_neck(-M_PI / 4, std::nullopt));
  EXPECT_TRUE(frame_with_neck(M_PI / 4, false));           // --view-cones off
  // At 360 degrees there is no cone to draw, unless asked for (then the close range only).
  const KeepawayScene full(known_keepaway(), 1, 640, 480);
  const SceneLayout& l = full.layout();
  EXPECT_TRUE(bare_grass(render_frame(full, 0, 640, 480),
                         l.to_pixel(-6.5 + 3.5 * std::cos(M_PI / 4), -4.0 + 3.5 * std::sin(M_PI / 4))));
  const KeepawayScene ringed(known_keepaway(), 1, 640, 480, true);
  EXPECT_FALSE(bare_grass(render_frame(ringed, 0, 640, 480), l.to_pixel(-6.5, -1.0)));
}

TEST(KeepawayScene, PassInFlightLastsUntilAnotherKeeperHasTheBall) {
  keepaway::KeepawayTrajectory t = known_keepaway();
  t.frames.resize(4, t.frames[0]);
  t.frames[0].pass_from = 0;
  t.frames[0].pass_to = 1;
  t.frames[1].holder = -1;
  t.frames[2].holder = -1;
  t.frames[3].holder = 1;
  const KeepawayScene scene(t, 1, 320, 240);
  EXPECT_EQ(scene.pass_receiver(0), 1);
  EXPECT_EQ(scene.pass_receiver(2), 1);
  EXPECT_EQ(scene.pass_receiver(3), -1);
  // A taker's touch ends it too.
  t.frames[2].kickers = {3};
  const KeepawayScene touched(t, 1, 320, 240);
  EXPECT_EQ(touched.pass_receiver(1), 1);
  EXPECT_EQ(touched.pass_receiver(2), -1);
}

TEST(KeepawayScene, SameFrameGivesTheSameBytes) {
  const KeepawayScene scene(known_keepaway(), 1, 320, 240);
  const Image a = render_frame(scene, 1, 320, 240);
  const Image b = render_frame(scene, 1, 320, 240);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(encode_png(a), encode_png(b));
  // And the two frames differ (the ball moved).
  EXPECT_NE(a.rgba, render_frame(scene, 0, 320, 240).rgba);
}

TEST(KeepawayScene, MatchesTheGoldenFrame) {
  // tests/data/render/keepaway_golden.png was rendered by this code from known_keepaway()
  // and checked by eye. Another Mesa or LLVM build may place anti-aliased edge pixels
  // differently, so: every channel within 3 levels, except at most 1 % of the pixels (the
  // edges: discs, lines and glyphs cover about 3 % of this frame).
  // TESTBED_WRITE_GOLDEN=1 writes it anew (then look at it before committing).
  const char* path = TESTBED_SOURCE_DIR "/tests/data/render/keepaway_golden.png";
  const KeepawayScene scene(known_keepaway(), 1, 640, 480);
  const Image img = render_frame(scene, 1, 640, 480);
  if (std::getenv("TESTBED_WRITE_GOLDEN")) write_png(path, img);
  const Image golden = read_png(path);
  ASSERT_EQ(img.rgba.size(), golden.rgba.size());
  std::size_t off = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    for (int c = 0; c < 4; ++c) {
      if (std::abs(img.rgba[i + c] - golden.rgba[i + c]) > 3) {
        ++off;
        break;
      }
    }
  }
  EXPECT_LE(off, img.rgba.size() / 4 / 100) << off << " pixels differ from the golden frame";
}

TEST(AcrobotScene, DrawsLinksAndJointsWhereThePoseSaysAndTheGoalLine) {
  acrobot::AcrobotTrajectory t;
  t.policy = "test";
  t.frames.push_back({0.0, 0.5, 0.7, 0.0, 0.0, 1.0});
  t.frames.push_back({0.2, 0.6, 0.8, 0.0, 0.0, 0.0});
  const AcrobotScene scene(t, 1, 640, 480);
  const Image img = render_frame(scene, 0, 640, 480);
  const SceneLayout& l = scene.layout();
  const AcrobotPose pose = acrobot_pose(t, t.frames[0]);
  // theta1 = 0.5 rad counter-clockwise from hanging: the elbow is right of and below the pivot.
  EXPECT_NEAR(pose.elbow.x, std::sin(0.5), 1e-12);
  EXPECT_NEAR(pose.elbow.y, -std::cos(0.5), 1e-12);
  expect_colour(img, l.to_pixel(0.0, 0.0), palette::kJoint, "pivot");
  expect_colour(img, l.to_pixel(pose.elbow.x / 2, pose.elbow.y / 2), palette::kLink1, "link 1");
  expect_colour(img, l.to_pixel((pose.elbow.x + pose.tip.x) / 2, (pose.elbow.y + pose.tip.y) / 2),
                palette::kLink2, "link 2");
  expect_colour(img, l.to_pixel(-1.8, t.l1), palette::kGoalLine, "goal line");
  expect_colour(img, l.to_pixel(-1.8, 0.0), palette::kBackground, "background");
}

TEST(Timeline, OneOutputFramePerRecordedFrameAtTheDefaultRate) {
  EXPECT_EQ(default_fps(10.0, 1.0), 10.0);
  EXPECT_EQ(default_fps(20.0, 2.0), 40.0);
  EXPECT_EQ(default_fps(10.0, 100.0), kMaxDefaultFps);
  const std::vector<std::size_t> all = sample_frames(5, 10.0, 10.0, 1.0);
  EXPECT_EQ(all, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  // Twice as fast at the same fps: every other frame, and always the last one.
  EXPECT_EQ(sample_frames(6, 10.0, 10.0, 2.0), (std::vector<std::size_t>{0, 2, 4, 5}));
  // Half speed at the same fps: each frame twice.
  EXPECT_EQ(sample_frames(3, 10.0, 10.0, 0.5), (std::vector<std::size_t>{0, 0, 1, 1, 2}));
  EXPECT_TRUE(sample_frames(0, 10.0, 10.0, 1.0).empty());
  // The count without the frames agrees, in every one of these cases.
  for (auto [n, fps, speed] :
       {std::tuple{5, 10.0, 1.0}, {6, 10.0, 2.0}, {3, 10.0, 0.5}, {1, 10.0, 1.0}})
    EXPECT_EQ(
        output_frame_count(static_cast<std::size_t>(n), 10.0, fps, speed),
        static_cast<double>(sample_frames(static_cast<std::size_t>(n), 10.0, fps, speed).size()));
}

TEST(Timeline, AnAbsurdStepEndsInsteadOfOverflowing) {
  // A step of 1e301 recorded frames per output frame once overflowed the cast to size_t
  // and looped forever (issue 16): now the first frame and the last.
  EXPECT_EQ(sample_frames(50, 10.0, 1e-300, 1.0), (std::vector<std::size_t>{0, 49}));
  EXPECT_GT(output_frame_count(50, 10.0, 240.0, 1e-300), 1e300);
}

TEST(RenderSettings, RejectsOddAndOutOfRangeSizesAndRates) {
  RenderSettings s;
  s.width = 641;
  EXPECT_THROW(check_render_settings(s), UserError);
  s.width = 8;
  EXPECT_THROW(check_render_settings(s), UserError);
  s.width = 640;
  s.fps = 0.0;
  EXPECT_THROW(check_render_settings(s), UserError);
  s.fps = 30.0;
  s.speed = -1.0;
  EXPECT_THROW(check_render_settings(s), UserError);
  s.speed = 2.0;
  EXPECT_NO_THROW(check_render_settings(s));
  EXPECT_EQ(parse_size("1280x720"), (std::pair<int, int>{1280, 720}));
  EXPECT_THROW(parse_size("1280"), UserError);
  EXPECT_THROW(parse_size("1280x720x3"), UserError);
}

}  // namespace
}  // namespace testbed::render
