#include "core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"

namespace testbed {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("testbed_atomic_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesAndReplacesLeavingNoTemporary) {
  const fs::path p = dir_ / "out.txt";
  write_file_atomic(p, "first");
  write_file_atomic(p, "second");
  EXPECT_EQ(read_file(p), "second");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
}

TEST_F(AtomicFile, MissingDirectoryIsAFileErrorNamingThePath) {
  const fs::path p = dir_ / "no" / "such" / "dir" / "out.txt";
  try {
    write_file_atomic(p, "x");
    FAIL() << "expected FileError";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFile, FailedReplaceKeepsTheOldFile) {
  // A directory in the way of the rename: the write fails, the old content stays.
  const fs::path p = dir_ / "target";
  fs::create_directories(p / "child");
  EXPECT_THROW(write_file_atomic(p, "new"), FileError);
  EXPECT_TRUE(fs::is_directory(p / "child"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 1) << "the temporary file must be removed";
}

TEST_F(AtomicFile, ReadMissingFileIsAFileError) {
  EXPECT_THROW(read_file(dir_ / "absent"), FileError);
}

}  // namespace
}  // namespace testbed
