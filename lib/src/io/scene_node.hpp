// The scene reader of scene_parse.cpp on a YAML node that is part of a larger file (a
// trajectory's frames), so that errors keep the file's own line and column.
#pragma once

#include <cagecheck/scene/scene.hpp>

#include <yaml-cpp/yaml.h>

#include <string>

namespace cagecheck::detail {

/// Reads and validates the scene held by `node`; throws SceneError (file `source`, the node's
/// line and column, the element's path within the scene).
Scene scene_from_node(const YAML::Node& node, const std::string& source);

}  // namespace cagecheck::detail
