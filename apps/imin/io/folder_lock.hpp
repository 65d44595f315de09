// One process at a time in a folder: an exclusive flock(2) on a file in it, held while the object lives and
// released by the system when the process ends, however it ends (`imin experiment`'s lock).
#pragma once

#include <string>

namespace imin_app {

class FolderLock {
 public:
  // Locks `path` (created if missing); throws "<folder>: another imin experiment is running in this folder; ..."
  // when another process holds it.
  explicit FolderLock(const std::string& path);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

}  // namespace imin_app
