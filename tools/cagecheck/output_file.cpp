#include "output_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace cagecheck::cli {

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::filesystem::path target(path);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::string hidden_name = ".";
  hidden_name += target.filename().string();
  hidden_name += ".XXXXXX";
  std::string pattern = (dir / hidden_name).string();
  const int fd = mkstemp(pattern.data());
  if (fd < 0) throw std::runtime_error(path + ": cannot create the output file: " + std::strerror(errno));
  // mkstemp creates the file for its owner only; give it the permissions any new file gets
  // (0666 less the umask), so that reports and pictures can be shared like other outputs.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      std::remove(pattern.c_str());
      throw std::runtime_error(path + ": cannot write the output file: " + std::strerror(err));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 || std::rename(pattern.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(pattern.c_str());
    throw std::runtime_error(path + ": cannot write the output file: " + std::strerror(err));
  }
}

}  // namespace cagecheck::cli
