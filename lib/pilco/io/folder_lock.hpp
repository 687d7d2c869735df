#pragma once
// An exclusive lock on an output folder, so that two pilco processes never write into the same
// run folder at once (two runs with the same --out, or a --resume of a run still running):
// the second is refused before it writes anything. The lock is flock(2) on the file
// ".pilco.lock" in the folder; the kernel releases it when the holder exits, however it exits,
// so a killed run never leaves a stale lock behind.
#include <filesystem>
#include <string>

namespace pilco {

class FolderLock {
 public:
  /// Creates `folder` if needed and locks it. Throws IoError when it cannot be created, or
  /// when another process holds the lock: "runs/x is in use by another pilco process (a run
  /// still running?); wait for it to end or choose another folder".
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  /// The name of the lock file inside the folder.
  static constexpr const char* kFileName = ".pilco.lock";

 private:
  int fd_ = -1;
};

}  // namespace pilco
