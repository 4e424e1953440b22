#pragma once
// An MP4 (H.264, yuv420p) made by piping raw RGBA frames into Debian's ffmpeg program
// (specs/platform.md section 5: the pipe keeps x264 out of our binary and video
// optional). ffmpeg writes to a temporary name that is renamed over the target only when
// it exits cleanly, so a failed encode leaves any older file whole.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace testbed::render {

// The ffmpeg executable on PATH, if any.
std::optional<std::filesystem::path> find_ffmpeg();

class VideoWriter {
 public:
  // Throws FileError when ffmpeg is missing or cannot be started.
  VideoWriter(const std::filesystem::path& target, int width, int height, double fps);
  ~VideoWriter();  // an unfinished video is abandoned: ffmpeg stopped, temporary removed
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const std::uint8_t* rgba);
  // Closes the pipe, waits for ffmpeg, checks that the file is a whole MP4 of every frame
  // written (mp4_check.hpp) and renames it into place; throws FileError naming the target
  // when ffmpeg failed or its file is not that.
  void finish();

 private:
  std::filesystem::path target_, temporary_;
  std::size_t frame_bytes_;
  std::uint64_t frames_ = 0;  // written to the pipe
  std::FILE* pipe_ = nullptr;
};

}  // namespace testbed::render
