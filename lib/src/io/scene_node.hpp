// The scene reader of scene_parse.cpp on a YAML node that is part of a larger file (a
// trajectory's frames), so that errors keep the file's own line and column.
#pragma once

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/scene/curved_scene.hpp>
#include <cagecheck/scene/scene.hpp>

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace cagecheck::detail {

/// Reads and validates the scene held by `node`; throws SceneError (file `source`, the node's
/// line and column, the element's path within the scene).
Scene scene_from_node(const YAML::Node& node, const std::string& source);

/// Every problem the reader finds in the scene file `path`, going on past an element it cannot
/// read (scene_file_problems, io/scene_problems.cpp, adds what verify would refuse): `root` and
/// `curved` receive the document and the scene read (curved outlines as parse_curved_scene
/// leaves them) when there is none.
std::vector<SceneError> reading_problems(const std::string& path, YAML::Node& root,
                                         CurvedScene& curved);

/// The scene of `text` with its curved outlines as read (curved_scene_file.cpp flattens them):
/// each curved element's polygon in `scene` is the bounding box of its control points, and the
/// reference point, unless given, that box's centre.
CurvedScene parse_curved_scene(const std::string& text, const std::string& source_name);

/// scene_element_place for text in memory.
std::optional<std::pair<int, int>> scene_element_place_in(const std::string& text,
                                                          const std::string& element);

}  // namespace cagecheck::detail
