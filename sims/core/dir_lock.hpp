#pragma once
// One writer per run or experiment directory: an flock on DIR/lock, held for the life of
// the object. The kernel releases it when the holder exits or is killed, so a killed run
// can be resumed at once; a second process gets a UserError naming the holder's PID.
// Shared holders coexist with each other but not with an exclusive one: the processes of
// `testbed experiment --cooperate` share their experiment directory, and a plain
// `testbed experiment` excludes them all.
#include <filesystem>
#include <memory>
#include <string>

namespace testbed {

class DirLock {
 public:
  enum class Mode { exclusive, shared };
  // Locks `dir` (which must exist), or throws UserError when another process holds it.
  explicit DirLock(const std::filesystem::path& dir, Mode mode = Mode::exclusive);
  // An exclusive lock of `dir`, or null when another process holds it (its PID, as the
  // holder wrote it, in `holder` when given).
  static std::unique_ptr<DirLock> try_lock(const std::filesystem::path& dir,
                                           std::string* holder = nullptr);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  DirLock() = default;
  // Takes the lock; false (and the holder's PID in `holder`) when another process has it.
  bool acquire(const std::filesystem::path& dir, Mode mode, std::string* holder);

  int fd_ = -1;
};

}  // namespace testbed
