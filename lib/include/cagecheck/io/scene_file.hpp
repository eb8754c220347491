// Reading scene files (YAML or JSON, format v1: docs/scene-format.md).
#pragma once

#include <cagecheck/scene/curved_scene.hpp>
#include <cagecheck/scene/scene.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cagecheck {

/// A malformed scene: the message names the file, line, column (1-based) and the element's path
/// (`robots[3].radius`). `what()` is the full message in the form `file:line:column: path: text`.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, int line, int column, std::string element, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& element() const { return element_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string element_;
  std::string message_;
};

/// Reads and validates a scene file. Throws SceneError on any problem, including an unreadable
/// file. Numbers are read exactly from their text.
Scene load_scene_file(const std::string& path);

/// Reads a scene file whose object or obstacles may have curved outlines (`path:`, SVG path
/// data; docs/scene-format.md). Each curved element's polygon in the result's `scene` is its
/// outer polygon at the default flattening tolerance, and the reference point, unless the file
/// gives it, the area centroid of the object's outer polygon there. Throws SceneError, also
/// where a curve has no polygons (its curves cross, or a part is too thin). load_scene_file
/// refuses curved outlines.
CurvedScene load_curved_scene_file(const std::string& path);

/// Same from text already in memory; `source_name` is used in messages.
CurvedScene parse_curved_scene_text(const std::string& text, const std::string& source_name);

/// Every problem of the scene file `path` that load_scene_file or verify would refuse it for, in
/// the file's order (line, then column): what `cagecheck check` reports. The reader goes on past
/// an element it cannot read (a robot, an obstacle, a key); a file that cannot be read or is not
/// YAML gives its one problem, and the overlaps at the pose are looked for only once nothing else
/// is wrong. Empty: the scene is valid.
std::vector<SceneError> scene_file_problems(const std::string& path);

/// Where `element` ("robots[2]", "obstacles[0]", "object") stands in the scene file `path`: its
/// line and column (1-based); empty when the file or the element is not found.
std::optional<std::pair<int, int>> scene_element_place(const std::string& path,
                                                       const std::string& element);

/// Same from text already in memory; `source_name` is used in messages.
Scene parse_scene(const std::string& text, const std::string& source_name);

}  // namespace cagecheck
