// A scene drawn elsewhere (an SVG drawing, a mask image) and the scene file it becomes
// (docs/cli.md, "import"): curved outlines as exact path data, robots, the reference point.
#pragma once

#include <cagecheck/geometry/curved_region.hpp>
#include <cagecheck/scene/scene.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// A scene drawn elsewhere (an SVG drawing, a mask image), before it is written as a scene file.
struct ImportedScene {
  std::string name;
  CurvedRegion object;
  std::optional<Point2> reference;
  std::vector<CurvedRegion> obstacles;
  std::vector<Robot> robots;
  std::optional<Rational> flatten_tolerance;   ///< written as the scene's `flatten_tolerance`
  std::vector<std::string> notes;              ///< comment lines for the file's head
  std::string object_element;                  ///< where the object came from (`path#outline`)
  std::vector<std::string> obstacle_elements;  ///< the same for each obstacle
};

/// The scene file (YAML, version 1) of an imported scene, every number exact; `source` names
/// where it came from in the file's head comment, with the notes and each shape's element.
std::string imported_scene_text(const ImportedScene& scene, const std::string& source);

}  // namespace cagecheck
