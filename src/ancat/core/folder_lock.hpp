#pragma once
/// \file
/// One writer per results folder (issue #15 item 3): an advisory lock (flock(2)) on FOLDER/<name>
/// held for the life of the object. The kernel drops it when the holder exits, however it exits
/// (SIGKILL included), so a stale lock never blocks a later --resume; the lock file itself stays
/// (empty of meaning once unlocked) and records the holder's process id for the message.

#include <filesystem>
#include <string>

namespace ancat::core {

/// An exclusive advisory lock on a file in a folder, taken without waiting.
class FolderLock {
 public:
  /// Tries to lock `folder`/`name` (created if missing); held() says whether it succeeded.
  FolderLock(const std::filesystem::path& folder, const std::string& name);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  /// True when this object holds the lock.
  bool held() const { return held_; }
  /// True when another process (or another FolderLock) holds it; false also when held().
  bool in_use() const { return fd_ >= 0 && !held_; }
  /// When not held: the holder's process id as recorded in the file ("" if unknown), or the reason
  /// the file could not be opened.
  const std::string& holder() const { return holder_; }

 private:
  int fd_ = -1;
  bool held_ = false;
  std::string holder_;
};

}  // namespace ancat::core
