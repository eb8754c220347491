// The bundled scenes under data/, as the tests load them.
#pragma once

#include <cagecheck/io/scene_file.hpp>

#include <string>

namespace cagecheck::test {

/// `relative` under the repository's data/ directory (CAGECHECK_DATA_DIR).
inline Scene data_scene(const std::string& relative) {
  return load_scene_file(std::string(CAGECHECK_DATA_DIR) + "/" + relative);
}

}  // namespace cagecheck::test
