#include "app/render_bench.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/bench_kit.hpp"
#include "core/json_file.hpp"
#include "evolve/arenas/keepaway_baseline_policy.hpp"
#include "evolve/play/recording.hpp"
#include "render/image.hpp"
#include "render/offscreen_context.hpp"
#include "render/scenes/keepaway.hpp"
#include "render/video_writer.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::cli {

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kFramesPerChunk = 60;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// `keepaway eval --policy hand-coded --seed 1`'s episode 0.
keepaway::KeepawayTrajectory hand_coded_episode() {
  const keepaway::Params params;
  return record_batch_episode<keepaway::KeepawayEpisode>(
      params, keepaway_baseline_factory(keepaway::Baseline::hand_coded, params, 1), 1, 0,
      "hand-coded");
}

// Best (least) seconds per frame of each part over the repeats.
struct SizeReport {
  int width = 0, height = 0;
  double clear_readback = 1e300, draw = 1e300, readback = 1e300, png = 1e300;
  double pipe_only = 1e300, video_end_to_end = 1e300;
  bool video = false;
};

SizeReport measure(const keepaway::KeepawayTrajectory& t, int width, int height, int repeats,
                   const std::filesystem::path& scratch) {
  SizeReport r;
  r.width = width;
  r.height = height;
  const render::KeepawayScene scene(t, 1, width, height);
  const auto context = render::make_osmesa_context(width, height);
  render::Painter painter(width, height);
  render::Image image(width, height);
  const std::size_t bytes = image.rgba.size();
  std::vector<render::Image> drawn(kFramesPerChunk, image);
  r.video = render::find_ffmpeg().has_value();
  for (int rep = 0; rep < repeats; ++rep) {
    // Baseline 1: an empty frame, cleared and read back.
    auto t0 = Clock::now();
    for (int k = 0; k < kFramesPerChunk; ++k) {
      painter.clear(render::palette::kBackground);
      painter.flush();
      const std::uint8_t* px = context->finish();
      std::copy(px, px + bytes, image.rgba.begin());
    }
    r.clear_readback = std::min(r.clear_readback, seconds_since(t0) / kFramesPerChunk);
    // Drawing (GL calls until glFinish returns) and read-back, timed apart.
    double draw = 0.0, readback = 0.0;
    for (int k = 0; k < kFramesPerChunk; ++k) {
      const std::size_t frame = static_cast<std::size_t>(k) % scene.frames();
      t0 = Clock::now();
      scene.draw(painter, frame);
      const std::uint8_t* px = context->finish();
      draw += seconds_since(t0);
      t0 = Clock::now();
      std::copy(px, px + bytes, drawn[static_cast<std::size_t>(k)].rgba.begin());
      readback += seconds_since(t0);
    }
    r.draw = std::min(r.draw, draw / kFramesPerChunk);
    r.readback = std::min(r.readback, readback / kFramesPerChunk);
    t0 = Clock::now();
    std::size_t sink = 0;
    for (const render::Image& img : drawn) sink += render::encode_png(img).size();
    r.png = std::min(r.png, seconds_since(t0) / kFramesPerChunk);
    if (sink == 0) std::fprintf(stderr, "bench render: empty PNG\n");
    if (!r.video) continue;
    // Baseline 2: already-drawn frames piped into ffmpeg.
    t0 = Clock::now();
    {
      render::VideoWriter video(scratch, width, height, 10.0);
      for (const render::Image& img : drawn) video.write(img.rgba.data());
      video.finish();
    }
    r.pipe_only = std::min(r.pipe_only, seconds_since(t0) / kFramesPerChunk);
    // The MP4 end to end: draw, read back, pipe.
    t0 = Clock::now();
    {
      render::VideoWriter video(scratch, width, height, 10.0);
      for (int k = 0; k < kFramesPerChunk; ++k) {
        scene.draw(painter, static_cast<std::size_t>(k) % scene.frames());
        const std::uint8_t* px = context->finish();
        std::copy(px, px + bytes, image.rgba.begin());
        video.write(image.rgba.data());
      }
      video.finish();
    }
    r.video_end_to_end = std::min(r.video_end_to_end, seconds_since(t0) / kFramesPerChunk);
  }
  std::filesystem::remove(scratch);
  return r;
}

}  // namespace

int render_bench(int repeats, bool json) {
  const keepaway::KeepawayTrajectory t = hand_coded_episode();
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() /
      ("testbed-bench-render-" + std::to_string(getpid()) + ".mp4");
  std::vector<SizeReport> reports;
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 480}}) {
    reports.push_back(measure(t, w, h, repeats, scratch));
  }
  const std::string renderer = render::make_osmesa_context(16, 16)->renderer();
  if (json) {
    Json rows = Json::array();
    for (const SizeReport& r : reports) {
      Json row{{"width", r.width},
               {"height", r.height},
               {"clear_readback_ms", 1e3 * r.clear_readback},
               {"draw_ms", 1e3 * r.draw},
               {"readback_ms", 1e3 * r.readback},
               {"png_ms", 1e3 * r.png},
               {"draw_readback_over_clear_readback", (r.draw + r.readback) / r.clear_readback},
               {"fps_png_frames", 1.0 / (r.draw + r.readback + r.png)}};
      if (r.video) {
        row["pipe_only_ms"] = 1e3 * r.pipe_only;
        row["video_end_to_end_ms"] = 1e3 * r.video_end_to_end;
        row["video_rate_over_pipe_rate"] = r.pipe_only / r.video_end_to_end;
      }
      rows.push_back(row);
    }
    print_bench_json("render", repeats,
                     {{"renderer", renderer}, {"frames_per_chunk", kFramesPerChunk}, {"sizes", rows}});
    return 0;
  }
  std::printf("bench render: a hand-coded keepaway episode, %s, best of %d chunks of %d frames\n",
              renderer.c_str(), repeats, kFramesPerChunk);
  for (const SizeReport& r : reports) {
    std::printf("%dx%d (ms per frame):\n", r.width, r.height);
    std::printf("  clear + read-back (baseline) %7.2f\n", 1e3 * r.clear_readback);
    std::printf(
        "  draw %7.2f   read-back %7.2f   -> (draw + read-back) / baseline %.2f (target <= 2)\n",
        1e3 * r.draw, 1e3 * r.readback, (r.draw + r.readback) / r.clear_readback);
    std::printf("  PNG encode %7.2f   -> PNG frames at %.0f fps\n", 1e3 * r.png,
                1.0 / (r.draw + r.readback + r.png));
    if (r.video) {
      std::printf(
          "  pipe drawn frames into ffmpeg (baseline) %7.2f   MP4 end to end %7.2f"
          "   -> rate ratio %.2f (target >= 0.8)\n",
          1e3 * r.pipe_only, 1e3 * r.video_end_to_end, r.pipe_only / r.video_end_to_end);
    } else {
      std::printf("  video: ffmpeg not on PATH, not measured\n");
    }
  }
  return 0;
}

}  // namespace testbed::cli
