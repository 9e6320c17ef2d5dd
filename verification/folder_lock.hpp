#pragma once
// One writer per results folder: `grainwave run` and `grainwave verify` hold an exclusive lock on
// OUT/.grainwave.lock (flock, so a killed run leaves no stale lock) for as long as they write,
// and a second run on the same folder is refused, naming the holder.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace grainwave::verification {

class FolderInUse : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FolderLock {
 public:
  // Creates the folder if needed. FolderInUse if another process holds it; std::runtime_error
  // if the lock file cannot be created.
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace grainwave::verification
