#include "render/render.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "core/error.hpp"
#include "render/image.hpp"
#include "render/offscreen_context.hpp"
#include "render/timeline.hpp"
#include "render/video_writer.hpp"

namespace testbed::render {

void check_render_settings(const RenderSettings& s) {
  if (s.width < kMinSide || s.height < kMinSide || s.width > kMaxWidth || s.height > kMaxHeight ||
      s.width % 2 != 0 || s.height % 2 != 0) {
    throw UsageError("--size: " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                     " is not allowed (even width 16 to 7680 and even height 16 to 4320: "
                     "H.264 in yuv420p needs even sides)");
  }
  if (s.fps && !(*s.fps >= kMinFps && *s.fps <= kMaxFps)) {
    throw UsageError("--fps: must be from 0.01 to 240");
  }
  if (!(s.speed >= kMinSpeed && s.speed <= kMaxSpeed)) {
    throw UsageError("--speed: must be from 0.001 to 1000");
  }
}

std::pair<int, int> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &extra) != 2) {
    throw UsageError("--size: '" + text + "' is not WIDTHxHEIGHT (for example 1280x720)");
  }
  return {w, h};
}

void prepare_output_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw FileError(dir.string() + ": cannot create the output directory (" + ec.message() + ")");
  }
  if (access(dir.c_str(), W_OK) != 0)
    throw FileError(dir.string() + ": output directory is not writable");
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("frame_") && name.ends_with(".png")) {
      throw FileError(dir.string() + ": already holds rendered frames (" + name +
                      "); choose another --out or remove them");
    }
  }
}

namespace {

// Draws the frame and reads it back into `image` (of the context's size).
void draw_into(const Scene& scene, std::size_t frame, Painter& painter, OffscreenContext& context,
               Image& image) {
  scene.draw(painter, frame);
  const std::uint8_t* pixels = context.finish();
  std::copy(pixels, pixels + image.rgba.size(), image.rgba.begin());
}

}  // namespace

Image render_frame(const Scene& scene, std::size_t frame, int width, int height) {
  const std::unique_ptr<OffscreenContext> context = make_osmesa_context(width, height);
  Painter painter(width, height);
  Image image(width, height);
  draw_into(scene, frame, painter, *context, image);
  return image;
}

void check_frame_budget(const std::vector<std::unique_ptr<Scene>>& scenes,
                        const RenderSettings& settings) {
  if (scenes.empty()) return;
  const double rate = scenes.front()->frame_rate();
  const double fps = settings.fps.value_or(default_fps(rate, settings.speed));
  double planned = 0.0;
  for (const auto& s : scenes)
    planned += output_frame_count(s->frames(), rate, fps, settings.speed);
  if (planned > kMaxOutputFrames) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "--fps %g with --speed %g would draw %.3g frames (at most %.0f): raise --speed "
                  "or lower --fps",
                  fps, settings.speed, planned, kMaxOutputFrames);
    throw UsageError(buf);
  }
}

RenderResult render_scenes(const std::vector<std::unique_ptr<Scene>>& scenes,
                           const RenderSettings& settings, const RenderProgress& progress) {
  check_render_settings(settings);
  RenderResult result;
  if (scenes.empty()) return result;
  const double rate = scenes.front()->frame_rate();
  for (const auto& s : scenes) {
    if (s->frame_rate() != rate)
      throw std::logic_error("render_scenes: scenes of different frame rates");
  }
  result.fps = settings.fps.value_or(default_fps(rate, settings.speed));
  check_frame_budget(scenes, settings);
  std::vector<std::vector<std::size_t>> plan;
  std::size_t total = 0;
  for (const auto& s : scenes) {
    plan.push_back(sample_frames(s->frames(), rate, result.fps, settings.speed));
    total += plan.back().size();
  }

  std::unique_ptr<VideoWriter> video;
  if (settings.video) {
    if (find_ffmpeg()) {
      video = std::make_unique<VideoWriter>(*settings.video, settings.width, settings.height,
                                            result.fps);
    } else {
      result.video_error = settings.video->string() +
                           ": no video written: the ffmpeg program is not on PATH (Debian package "
                           "ffmpeg; scripts/setup installs it); the PNG frames are in " +
                           settings.out_dir.string();
    }
  }
  const std::unique_ptr<OffscreenContext> context =
      make_osmesa_context(settings.width, settings.height);
  Painter painter(settings.width, settings.height);
  Image image(settings.width, settings.height);
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (std::size_t frame : plan[s]) {
      draw_into(*scenes[s], frame, painter, *context, image);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06zu.png", result.frames + 1);
      write_png(settings.out_dir / name, image);
      if (video) video->write(image.rgba.data());
      ++result.frames;
      if (progress) progress(result.frames, total);
    }
  }
  if (video) video->finish();
  return result;
}

}  // namespace testbed::render
