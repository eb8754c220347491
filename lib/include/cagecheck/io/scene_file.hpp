// Reading scene files (YAML or JSON, format v1: docs/scene-format.md).
#pragma once

#include <cagecheck/scene/scene.hpp>

#include <stdexcept>
#include <string>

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

/// Same from text already in memory; `source_name` is used in messages.
Scene parse_scene(const std::string& text, const std::string& source_name);

}  // namespace cagecheck
