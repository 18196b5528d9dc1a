#pragma once
// An exclusive advisory lock on a file (flock), held for the object's lifetime: serializes work on a shared
// folder between processes, e.g. two batches rendering into one dataset cache.
#include <string>

namespace mvp::eval {

class ExclusiveFileLock {
 public:
  // Creates `path` when missing and blocks until the lock is granted. Throws mvp::Error when the file
  // cannot be opened or locked.
  explicit ExclusiveFileLock(const std::string& path);
  ~ExclusiveFileLock();
  ExclusiveFileLock(const ExclusiveFileLock&) = delete;
  ExclusiveFileLock& operator=(const ExclusiveFileLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace mvp::eval
