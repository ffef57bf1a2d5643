// An exclusive lock (flock) on a directory, held while the object lives and released by
// the kernel when the process ends however it ends: how two testbed processes keep out of
// one output or results directory. The lock is on the directory itself (its inode), so a
// rename does not lose it.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>

namespace testbed::common {

class DirectoryLock {
 public:
  // Locks `dir` without waiting: nothing when another process (or another lock in this
  // one) holds it. Throws std::system_error when `dir` cannot be opened as a directory,
  // which a symbolic link never is.
  static std::optional<DirectoryLock> TryLock(const std::filesystem::path& dir);

  DirectoryLock(DirectoryLock&& other) noexcept;
  DirectoryLock& operator=(DirectoryLock&& other) noexcept;
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  ~DirectoryLock();

  // Whether `dir` (not followed if a symbolic link) is the directory this lock holds.
  bool Holds(const std::filesystem::path& dir) const;

 private:
  explicit DirectoryLock(int fd);
  int fd_ = -1;
};

}  // namespace testbed::common
