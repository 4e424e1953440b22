// DirLock's modes: flock locks belong to open file descriptions, so two locks taken in one
// process conflict as two processes' would, and the modes can be tested here.
#include "core/dir_lock.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/error.hpp"

namespace testbed {
namespace {

namespace fs = std::filesystem;

class DirLockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dir-lock-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(DirLockTest, SharedHoldersCoexistAndExcludeAnExclusiveOne) {
  {
    const DirLock a(dir_, DirLock::Mode::shared), b(dir_, DirLock::Mode::shared);
    try {
      const DirLock c(dir_);
      FAIL() << "an exclusive lock beside shared ones";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find("is in use by process " + std::to_string(::getpid())),
                std::string::npos)
          << e.what();
    }
    EXPECT_EQ(DirLock::try_lock(dir_), nullptr);
  }
  // Released with its holders.
  const DirLock exclusive(dir_);
  EXPECT_THROW(DirLock(dir_, DirLock::Mode::shared), UserError);
}

TEST_F(DirLockTest, TryLockClaimsOnceUntilReleased) {
  std::unique_ptr<DirLock> first = DirLock::try_lock(dir_);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(DirLock::try_lock(dir_), nullptr);
  first.reset();
  EXPECT_NE(DirLock::try_lock(dir_), nullptr);
  EXPECT_THROW(DirLock::try_lock(dir_ / "absent"), FileError);
}

}  // namespace
}  // namespace testbed
