#pragma once
// One writer per run or experiment directory: an exclusive flock on DIR/lock, held for the
// life of the object. The kernel releases it when the holder exits or is killed, so a
// killed run can be resumed at once; a second process gets a UserError naming the
// holder's PID.
#include <filesystem>

namespace testbed {

class DirLock {
 public:
  // Locks `dir` (which must exist), or throws UserError when another process holds it.
  explicit DirLock(const std::filesystem::path& dir);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace testbed
