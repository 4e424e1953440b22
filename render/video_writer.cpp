#include "render/video_writer.hpp"

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <string>
#include <system_error>

#include "core/error.hpp"
#include "render/mp4_check.hpp"

namespace testbed::render {

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::optional<std::filesystem::path> find_ffmpeg() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path candidate =
        std::filesystem::path(dirs.substr(start, end - start)) / "ffmpeg";
    std::error_code ec;
    if (end > start && std::filesystem::is_regular_file(candidate, ec) &&
        access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    start = end + 1;
  }
  return std::nullopt;
}

VideoWriter::VideoWriter(const std::filesystem::path& target, int width, int height, double fps)
    : target_(target), frame_bytes_(static_cast<std::size_t>(width) * height * 4) {
  const std::optional<std::filesystem::path> ffmpeg = find_ffmpeg();
  if (!ffmpeg) {
    throw FileError(target.string() +
                    ": cannot write the video: the ffmpeg program is not on PATH (Debian "
                    "package ffmpeg; scripts/setup installs it)");
  }
  const std::filesystem::path dir =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw FileError(target.string() + ": cannot write the video: directory " + dir.string() +
                    " does not exist");
  }
  if (access(dir.c_str(), W_OK) != 0) {
    throw FileError(target.string() + ": cannot write the video: directory " + dir.string() +
                    " is not writable");
  }
  std::string hidden = ".";  // appended piecewise: GCC 12 misreads a chain of + (-Wrestrict)
  hidden += target.filename().string();
  hidden += ".partial.";
  hidden += std::to_string(getpid());
  temporary_ = dir / hidden;
  // If ffmpeg dies, writing to the pipe must fail with EPIPE rather than kill us.
  std::signal(SIGPIPE, SIG_IGN);
  char geometry[64], rate[64];
  std::snprintf(geometry, sizeof geometry, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  const std::string command = shell_quote(ffmpeg->string()) +
                              " -loglevel error -y -f rawvideo -pix_fmt rgba -s " + geometry +
                              " -r " + rate + " -i - -c:v libx264 -pix_fmt yuv420p -f mp4 " +
                              shell_quote(temporary_.string());
  pipe_ = popen(command.c_str(), "w");
  if (pipe_ == nullptr) throw FileError(target.string() + ": cannot start ffmpeg");
}

VideoWriter::~VideoWriter() {
  if (pipe_ != nullptr) {
    pclose(pipe_);
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }
}

void VideoWriter::write(const std::uint8_t* rgba) {
  if (std::fwrite(rgba, 1, frame_bytes_, pipe_) != frame_bytes_) {
    throw FileError(target_.string() + ": ffmpeg stopped reading frames (see its message above)");
  }
  ++frames_;
}

void VideoWriter::finish() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  std::error_code ec;
  if (status != 0) {
    std::filesystem::remove(temporary_, ec);
    throw FileError(target_.string() + ": ffmpeg failed (exit status " + std::to_string(status) +
                    ")");
  }
  // ffmpeg exits 0 after "Error writing trailer" on a full disk: the file must be a whole
  // MP4 holding every frame sent.
  const auto samples = mp4_sample_count(temporary_);
  std::string fault;
  if (const auto* why = std::get_if<std::string>(&samples))
    fault = "the file ffmpeg wrote " + *why;
  else if (std::get<std::uint64_t>(samples) != frames_)
    fault = "the file ffmpeg wrote holds " + std::to_string(std::get<std::uint64_t>(samples)) +
            " of the " + std::to_string(frames_) + " frames sent";
  if (!fault.empty()) {
    std::filesystem::remove(temporary_, ec);
    throw FileError(target_.string() + ": no video written: " + fault +
                    " (a full disk? see ffmpeg's message above)");
  }
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) {
    std::filesystem::remove(temporary_, ec);
    throw FileError(target_.string() + ": cannot move the finished video into place");
  }
}

}  // namespace testbed::render
