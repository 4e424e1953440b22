// testbed render end to end: frames and video from a baseline, from a saved trajectory,
// and its answers to bad input.
#include <cstdio>

#include "app/cli_fixture.hpp"
#include "app/tiny_configs.hpp"
#include "core/json_file.hpp"
#include "render/image.hpp"
#include "trajectory/file.hpp"
#include "trajectory/keepaway.hpp"

namespace testbed {
namespace {

using RenderCli = Cli;

std::size_t count_frames(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("frame_") && name.ends_with(".png")) ++n;
  }
  return n;
}

bool have_program(const char* name) {
  return std::system((std::string("command -v ") + name + " >/dev/null 2>&1").c_str()) == 0;
}

TEST_F(RenderCli, RendersARecordedTrajectoryFrameByFrame) {
  // Keepaway records one frame per cycle, the reset included.
  ASSERT_EQ(run("keepaway eval --policy always-hold --episodes 1 --record ep.json").code, 0);
  const Result r = run("render --trajectory ep.json --out frames --size 320x240");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::size_t recorded = trajectory::load(dir_ / "ep.json", keepaway::keepaway_trajectory_from_json).frames.size();
  EXPECT_EQ(count_frames(dir_ / "frames"), recorded);
  const render::Image first = render::read_png(dir_ / "frames" / "frame_000001.png");
  EXPECT_EQ(first.width, 320);
  EXPECT_EQ(first.height, 240);
  // Rendering the same trajectory again gives the same bytes.
  ASSERT_EQ(run("render --trajectory ep.json --out again --size 320x240").code, 0);
  EXPECT_EQ(slurp(dir_ / "frames" / "frame_000002.png"),
            slurp(dir_ / "again" / "frame_000002.png"));
  // A second render into the same directory is refused rather than mixed in.
  const Result again = run("render --trajectory ep.json --out frames --size 320x240");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("already holds rendered frames"), std::string::npos) << again.err;
}

// A double-pole champion: 30 s recorded by default (a balancer would last 100 000
// decisions), one frame per decision (50 fps), the cap raised or lowered with --set.
TEST_F(RenderCli, RendersADoublePoleChampion) {
  write("dpv.toml", kTinyDoublePole);
  ASSERT_EQ(run("train dpv.toml --out dpv --quiet").code, 0);
  ASSERT_EQ(read_json_file(dir_ / "dpv/champion.json")["task"], "doublepole");
  const Result r = run("render dpv/champion.json --out frames --size 96x54 --speed 6");
  ASSERT_EQ(r.code, 0) << r.err;
  // 1 500 decisions at 50 per second, six times real time, 50 x 6 capped at 60 fps: one
  // frame every 5 decisions, and the last.
  EXPECT_EQ(count_frames(dir_ / "frames"), 1500u / 5 + 1);
  const Result shorter =
      run("render dpv/champion.json --out short --size 96x54 --set doublepole.max_decisions=20");
  ASSERT_EQ(shorter.code, 0) << shorter.err;
  EXPECT_EQ(count_frames(dir_ / "short"), 21u);
  expect_bad_input({{"render dpv/champion.json --out e --episodes 627", "626 start states"},
                    {"render hand-coded --task doublepole --out b", "must be a policy file"}});
}

// `eval --record` writes the long test's episode; rendered, it is the episode render plays.
TEST_F(RenderCli, ADoublePoleTrajectoryRendersAsTheEpisodeItRecorded) {
  write("dpv.toml", kTinyDoublePole);
  ASSERT_EQ(run("train dpv.toml --out dpv --quiet").code, 0);
  const std::string cap = " --set doublepole.max_decisions=40";
  ASSERT_EQ(run("eval dpv/champion.json --record ep.json" + cap).code, 0);
  const Json recorded = read_json_file(dir_ / "ep.json");
  EXPECT_EQ(recorded["task_id"], "doublepole-v1");
  EXPECT_EQ(recorded["frames"].size(), recorded["decisions"].get<std::size_t>() + 1);
  ASSERT_EQ(run("render --trajectory ep.json --out saved --size 96x54").code, 0);
  ASSERT_EQ(run("render dpv/champion.json --out played --size 96x54" + cap).code, 0);
  EXPECT_EQ(count_frames(dir_ / "saved"), recorded["frames"].size());
  EXPECT_EQ(count_frames(dir_ / "saved"), count_frames(dir_ / "played"));
  EXPECT_EQ(slurp(dir_ / "saved" / "frame_000020.png"),
            slurp(dir_ / "played" / "frame_000020.png"));
  expect_bad_input({{"eval dpv/champion.json --record nowhere/ep.json", "does not exist"}});
}

TEST_F(RenderCli, SpeedAndFpsResampleTheRecording) {
  ASSERT_EQ(run("render pump --out normal --size 160x120").code, 0);
  ASSERT_EQ(run("render pump --out fast --size 160x120 --speed 2").code, 0);
  const std::size_t normal = count_frames(dir_ / "normal"), fast = count_frames(dir_ / "fast");
  // At the default fps (recorded rate x speed) every decision is one frame either way.
  EXPECT_EQ(fast, normal);
  ASSERT_EQ(run("render pump --out slow-fps --size 160x120 --speed 2 --fps 5").code, 0);
  // 5 fps at twice real time: every other decision before the last (ceil(steps / 2) of
  // them), plus the last.
  const std::size_t steps = normal - 1;
  EXPECT_EQ(count_frames(dir_ / "slow-fps"), (steps + 1) / 2 + 1);
}

TEST_F(RenderCli, VideoHasOneFramePerPng) {
  if (!have_program("ffmpeg") || !have_program("ffprobe")) {
    GTEST_SKIP() << "ffmpeg/ffprobe not installed (Debian package ffmpeg): video not tested";
  }
  const Result r = run("render hand-coded --episodes 2 --out frames --video ep.mp4 --size 320x240");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::size_t pngs = count_frames(dir_ / "frames");
  const Result probe = [&] {
    Result p;
    const std::string cmd =
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
        "stream=nb_read_frames,codec_name,pix_fmt,width,height -of csv=p=0 '" +
        (dir_ / "ep.mp4").string() + "'";
    FILE* f = popen(cmd.c_str(), "r");
    char buf[256] = {};
    if (f != nullptr && std::fgets(buf, sizeof buf, f) != nullptr) p.out = buf;
    p.code = f != nullptr ? pclose(f) : -1;
    return p;
  }();
  ASSERT_EQ(probe.code, 0);
  EXPECT_EQ(probe.out, "h264,320,240,yuv420p," + std::to_string(pngs) + "\n");
  // No temporary file left beside the video.
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".partial."), std::string::npos);
}

TEST_F(RenderCli, MissingFfmpegIsAnErrorButTheFramesAreWritten) {
  const std::string saved = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  setenv("PATH", dir_.c_str(), 1);  // a directory with no ffmpeg in it
  const Result r = run("render pump --out frames --video v.mp4 --size 160x120");
  setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("ffmpeg"), std::string::npos) << r.err;
  EXPECT_GT(count_frames(dir_ / "frames"), 10u);
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
}

// Issue 16: ffmpeg exits 0 after "Error writing trailer" on a full disk. A stand-in that
// does the same (reads every frame, leaves 8 KB of no MP4, exits 0) must not pass.
TEST_F(RenderCli, AnFfmpegThatExitsZeroWithABrokenFileIsAFailure) {
  const fs::path bin = dir_ / "bin";
  fs::create_directories(bin);
  {
    std::FILE* f = std::fopen((bin / "ffmpeg").c_str(), "w");
    std::fputs(
        "#!/bin/sh\n/bin/cat >/dev/null\nfor last; do :; done\n"
        "/usr/bin/head -c 8192 /dev/zero >\"$last\"\nexit 0\n",
        f);
    std::fclose(f);
  }
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const std::string saved = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  setenv("PATH", (bin.string() + ":" + saved).c_str(), 1);
  const Result r = run("render pump --out frames --video v.mp4 --size 160x120");
  setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(r.code, 2);  // a FileError, as for any file that cannot be written
  EXPECT_NE(r.err.find("v.mp4: no video written: the file ffmpeg wrote"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".partial."), std::string::npos);
}

TEST_F(RenderCli, RejectsBadInput) {
  std::FILE* f = std::fopen((dir_ / "not-json.json").c_str(), "w");
  std::fputs("{\"format\": \"testbed-trajectory\", \"version\": 1, \"task\": \"keepaway\"}", f);
  std::fclose(f);
  f = std::fopen((dir_ / "a-file").c_str(), "w");
  std::fclose(f);
  expect_bad_input({
      {"render hand-coded --out o --size 641x480", "--size"},
      {"render hand-coded --out o --size 1280", "--size"},
      {"render hand-coded --out o --size 8x8", "--size"},
      {"render hand-coded --out o --fps 0", "--fps"},
      {"render hand-coded --out o --speed 0", "--speed"},
      {"render hand-coded --out o --fps 1e-300", "--fps: must be from 0.01 to 240"},
      {"render hand-coded --out o --speed 0.001 --fps 240 --size 160x120", "would draw"},
      {"render hand-coded --task soccer --out o", "unknown task 'soccer'"},
      {"render pump --task keepaway --out o", "pump"},
      {"render hand-coded", "--out"},
      {"render --trajectory missing.json --out o", "missing.json"},
      {"render --trajectory not-json.json --out o", "not-json.json"},
      {"render hand-coded --out a-file/frames --size 160x120", "a-file"},
      // Checked before a frame is drawn (issue 16: '.' drew every frame first, nodir/ left
      // an empty frame folder).
      {"render hand-coded --out o --video . --size 160x120", "--video .: is a folder"},
      {"render hand-coded --out o --video nodir/v.mp4 --size 160x120", "'nodir' does not exist"},
      // View cones are keepaway's: another task refuses the flag, as it does a bad value.
      {"render pump --task acrobot --out o --view-cones on", "only keepaway scenes have view cones"},
      {"render hand-coded --out o --view-cones maybe", "--view-cones: 'maybe' is not one of on, off"},
  });
  // Nothing was rendered by any of them.
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

// Issue 16: --episodes was ignored with --trajectory, and a radius of -1 or 1e300 was drawn.
TEST_F(RenderCli, TrajectoryFlagsAndBodiesAreChecked) {
  ASSERT_EQ(run("keepaway eval --policy always-hold --episodes 1 --record ep.json").code, 0);
  const Json recorded = read_json_file(dir_ / "ep.json");
  const auto variant = [&](const std::string& name, const char* key, const Json& value) {
    Json doc = recorded;
    doc[key] = value;
    write_json_file(dir_ / name, doc);
  };
  variant("negative.json", "player_radius", -1.0);
  variant("huge.json", "ball_radius", 1e300);
  Json far = recorded;
  far["frames"][0]["ball"][0] = 1e300;
  write_json_file(dir_ / "far.json", far);
  expect_bad_input({
      {"render --trajectory ep.json --out o --episodes 3", "--episodes do not apply"},
      {"render --trajectory ep.json --out o --seed 2", "--seed do not apply"},
      {"render --trajectory ep.json --out o --task acrobot", "--task do not apply"},
      {"render --trajectory negative.json --out o", "negative.json: key 'player_radius'"},
      {"render --trajectory huge.json --out o", "huge.json: key 'ball_radius'"},
      {"render --trajectory far.json --out o", "far.json: frame 0: 'ball' x"},
  });
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

}  // namespace
}  // namespace testbed
