// Writing a report file so that a failure never leaves a partial file behind.
#pragma once

#include <string>

namespace cagecheck::cli {

/// Writes `content` to `path` through a temporary file in the same directory and a rename.
/// Throws std::runtime_error with a message naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace cagecheck::cli
