#pragma once
// Rendering recorded episodes: every output frame is drawn off-screen, written as
// OUT/frame_000001.png, ... (numbered across episodes), and, when asked, piped into ffmpeg
// for an MP4. The scenes must all have the settings' size and one recorded frame rate.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/image.hpp"
#include "render/scene.hpp"

namespace testbed::render {

inline constexpr int kMinSide = 16, kMaxWidth = 7680, kMaxHeight = 4320;
inline constexpr double kMinFps = 0.01, kMaxFps = 240.0, kMinSpeed = 0.001, kMaxSpeed = 1000.0;
// More output frames than this (55 minutes of video at 60 fps) is a mistake in --fps or
// --speed, not a video.
inline constexpr double kMaxOutputFrames = 2e5;

struct RenderSettings {
  int width = 1280, height = 720;
  std::optional<double> fps;  // default: default_fps(recorded rate, speed)
  double speed = 1.0;
  std::filesystem::path out_dir;
  std::optional<std::filesystem::path> video;
  // Keepaway: draw the players' view cones (unset: when the episode's vision is restricted).
  std::optional<bool> view_cones;
};

// Throws UsageError naming the flag (--size, --fps, --speed) and what is allowed.
void check_render_settings(const RenderSettings& s);
// Throws UsageError (naming --fps and --speed) when the scenes would take more than
// kMaxOutputFrames frames; render_scenes checks it too, but a caller can before touching
// the output directory.
void check_frame_budget(const std::vector<std::unique_ptr<Scene>>& scenes,
                        const RenderSettings& settings);
// Creates the directory if needed. Throws FileError when it cannot be created or written,
// or already holds frames (frame_*.png), which a new render would mix with its own.
void prepare_output_dir(const std::filesystem::path& dir);
// "WxH" -> (W, H); throws UsageError naming --size.
std::pair<int, int> parse_size(const std::string& text);

struct RenderResult {
  std::size_t frames = 0;
  double fps = 0.0;
  // Set when a video was asked for but ffmpeg is not installed: the frames are written,
  // the video is not.
  std::optional<std::string> video_error;
};

using RenderProgress = std::function<void(std::size_t done, std::size_t total)>;

// One frame of a scene, drawn in a context of its own (for tests and single stills).
Image render_frame(const Scene& scene, std::size_t frame, int width, int height);

RenderResult render_scenes(const std::vector<std::unique_ptr<Scene>>& scenes,
                           const RenderSettings& settings, const RenderProgress& progress = {});

}  // namespace testbed::render
