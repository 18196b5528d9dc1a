#include "eval/batch/file_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace mvp::eval {

ExclusiveFileLock::ExclusiveFileLock(const std::string& path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path, "", std::string("cannot open the lock file: ") + std::strerror(errno));
  int status;
  do {
    status = ::flock(fd_, LOCK_EX);
  } while (status != 0 && errno == EINTR);
  if (status != 0) {
    const int error = errno;
    ::close(fd_);
    throw Error(path, "", std::string("cannot lock: ") + std::strerror(error));
  }
}

ExclusiveFileLock::~ExclusiveFileLock() { ::close(fd_); }  // closing releases the lock

}  // namespace mvp::eval
