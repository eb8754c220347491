#include "io/text_file.hpp"

#include <cagecheck/io/scene_file.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cagecheck::detail {

std::string read_text_file(const std::string& path, const std::string& kind) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw SceneError(path, 0, 0, "", "is a directory, not a " + kind + " file");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw SceneError(
        path, 0, 0, "",
        std::string("cannot open the file: ") + (err ? std::strerror(err) : "unknown reason"));
  }
  // The size first: a huge file is refused without reading it (a regular file reports its size;
  // a pipe or device does not, and is read up to the limit).
  const auto size = std::filesystem::file_size(path, ec);
  const std::string too_large = "the file is larger than 64 MiB; refusing to read it";
  if (!ec && size > kMaxInputFileBytes) throw SceneError(path, 0, 0, "", too_large);
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputFileBytes) throw SceneError(path, 0, 0, "", too_large);
  }
  if (in.bad())
    throw SceneError(path, 0, 0, "", "cannot read the file: " + std::string(std::strerror(errno)));
  if (text.find('\0') != std::string::npos) {
    throw SceneError(path, 0, 0, "", "the file contains a NUL byte; is it a text file?");
  }
  return text;
}

}  // namespace cagecheck::detail
