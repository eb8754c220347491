// The bundled scenes under data/, as the tests load them.
#pragma once

#include <cagecheck/io/scene_file.hpp>

#include <string>

namespace cagecheck::test {

/// The path of `relative` under the repository's data/ directory (CAGECHECK_DATA_DIR).
inline std::string data_path(const std::string& relative) {
  return std::string(CAGECHECK_DATA_DIR) + "/" + relative;
}

/// The scene `relative` under data/.
inline Scene data_scene(const std::string& relative) {
  return load_scene_file(data_path(relative));
}

}  // namespace cagecheck::test
