// The MP4 check that judges ffmpeg by its output (issue 16: a full disk gave exit 0 and an
// unplayable 8 KB file).
#include "render/mp4_check.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <vector>

#include "render/video_writer.hpp"

namespace testbed::render {
namespace {

namespace fs = std::filesystem;

std::string box(const std::string& type, const std::string& body) {
  const std::uint32_t size = static_cast<std::uint32_t>(8 + body.size());
  std::string out;
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>(size >> shift & 0xff);
  return out + type + body;
}

// stsz: version/flags, common sample size 0, count, then one size per sample.
std::string stsz(std::uint32_t count) {
  std::string body(8, '\0');
  for (int shift = 24; shift >= 0; shift -= 8) body += static_cast<char>(count >> shift & 0xff);
  return box("stsz", body + std::string(4 * count, '\1'));
}

class Mp4Check : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mp4check-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return dir_ / name;
  }
  fs::path dir_;
};

std::string minimal_mp4(std::uint32_t frames) {
  const std::string stbl = box("stbl", stsz(frames));
  const std::string moov = box("moov", box("trak", box("mdia", box("minf", stbl))));
  return box("ftyp", "isom") + box("mdat", std::string(100, 'x')) + moov;
}

TEST_F(Mp4Check, CountsTheSamplesOfAWholeFile) {
  const auto n = mp4_sample_count(write("ok.mp4", minimal_mp4(7)));
  ASSERT_TRUE(std::holds_alternative<std::uint64_t>(n)) << std::get<std::string>(n);
  EXPECT_EQ(std::get<std::uint64_t>(n), 7u);
}

TEST_F(Mp4Check, EveryTruncationAndAMissingTrailerIsRefused) {
  const std::string whole = minimal_mp4(3);
  for (std::size_t cut = 0; cut < whole.size(); ++cut) {
    const auto n = mp4_sample_count(write("cut.mp4", whole.substr(0, cut)));
    EXPECT_TRUE(std::holds_alternative<std::string>(n)) << "cut at " << cut;
  }
  // What a full disk leaves: header and frame data, no 'moov' (written with the trailer).
  const auto no_moov =
      mp4_sample_count(write("nomoov.mp4", box("ftyp", "isom") + box("mdat", "x")));
  ASSERT_TRUE(std::holds_alternative<std::string>(no_moov));
  EXPECT_EQ(std::get<std::string>(no_moov), "has no 'moov' box");
  const auto zeros = mp4_sample_count(write("zeros.mp4", std::string(8192, '\0')));
  EXPECT_TRUE(std::holds_alternative<std::string>(zeros));
  EXPECT_TRUE(std::holds_alternative<std::string>(mp4_sample_count(dir_ / "absent.mp4")));
}

// ffmpeg's own files, whole and cut short, when ffmpeg is installed.
TEST_F(Mp4Check, AgreesWithFfmpegsFiles) {
  if (!find_ffmpeg()) GTEST_SKIP() << "ffmpeg not installed (Debian package ffmpeg)";
  const fs::path video = dir_ / "v.mp4";
  {
    VideoWriter writer(video, 64, 48, 25.0);
    std::vector<std::uint8_t> frame(64 * 48 * 4);
    for (int i = 0; i < 9; ++i) {
      std::fill(frame.begin(), frame.end(), static_cast<std::uint8_t>(20 * i));
      writer.write(frame.data());
    }
    writer.finish();
  }
  const auto n = mp4_sample_count(video);
  ASSERT_TRUE(std::holds_alternative<std::uint64_t>(n)) << std::get<std::string>(n);
  EXPECT_EQ(std::get<std::uint64_t>(n), 9u);
  std::ifstream in(video, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  for (std::size_t cut = 0; cut < bytes.size(); cut += 97) {
    const auto c = mp4_sample_count(write("cut.mp4", bytes.substr(0, cut)));
    EXPECT_TRUE(std::holds_alternative<std::string>(c)) << "cut at " << cut;
  }
}

}  // namespace
}  // namespace testbed::render
