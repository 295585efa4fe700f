// Writes through a temporary file and rename(2), which replaces the target in one step. Every
// write, the flush to disk and the close are checked: a full disk (ENOSPC) or a file-size limit
// (EFBIG) shows as the error it is, and the target is then left as it was.
#include "learning/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>

namespace arplan::learning {

namespace {

[[noreturn]] void fail(const std::string& path, const char* doing, int error) {
  throw std::runtime_error(path + ": cannot " + doing + ": " + std::strerror(error));
}

// Writes all of `data` to fd; returns 0, or the errno of the write that failed.
int write_all(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data.remove_prefix(static_cast<size_t>(n));
  }
  return 0;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "write", errno);
  int error = write_all(fd, content);
  const char* doing = "write";
  if (error == 0 && ::fsync(fd) != 0) {
    error = errno;
    doing = "flush";
  }
  if (::close(fd) != 0 && error == 0) {
    error = errno;
    doing = "close";
  }
  if (error == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = errno;
    doing = "replace";
  }
  if (error != 0) {
    ::unlink(tmp.c_str());
    fail(path, doing, error);
  }
}

}  // namespace arplan::learning
