#include "lbm/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace lbm::io {

namespace {
std::runtime_error system_error(const std::string& action, const std::string& path) {
  return std::runtime_error("cannot " + action + " '" + path + "': " + std::strerror(errno));
}
}  // namespace

void write_file_atomically(const std::string& path, const std::string& bytes) {
  const std::string temporary = path + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw system_error("create", temporary);
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const auto error = system_error("write", temporary);
      ::close(fd);
      ::unlink(temporary.c_str());
      throw error;
    }
    written += std::size_t(n);
  }
  const bool flushed = ::fsync(fd) == 0;
  const bool closed = ::close(fd) == 0;
  if (!flushed || !closed) {
    const auto error = system_error("flush", temporary);
    ::unlink(temporary.c_str());
    throw error;
  }
  rename_file(temporary, path);
}

void rename_file(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + from + "' to '" + to +
                             "': " + std::strerror(errno));
}

void require_directory(const std::string& path, const std::string& what) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throw system_error("use " + what + " directory", path);
  if (!S_ISDIR(info.st_mode))
    throw std::runtime_error("cannot use " + what + " directory '" + path + "': not a directory");
}

}  // namespace lbm::io
