// Reading a whole input text file (scene, trajectory, witness) with the same guards for all:
// not a directory, openable (with the operating system's reason when not), at most 64 MiB
// (refused before reading it), no NUL byte. Problems are SceneErrors without a place in the file
// (line and column 0), since no line was read.
#pragma once

#include <cstddef>
#include <string>

namespace cagecheck::detail {

/// Largest input file read, in bytes (docs/scene-format.md).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

/// The file's text; `kind` names what it should be in messages ("scene", "trajectory", ...).
std::string read_text_file(const std::string& path, const std::string& kind);

}  // namespace cagecheck::detail
