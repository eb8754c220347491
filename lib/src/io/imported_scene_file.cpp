// An imported scene written as a scene file (docs/scene-format.md): exact numbers, curves as
// path data, a head comment that says where each shape came from.
#include <cagecheck/io/imported_scene.hpp>

#include <cagecheck/io/svg_path.hpp>

#include <sstream>

namespace cagecheck {
namespace {

// A double-quoted YAML scalar (YAML's double-quoted escapes are JSON's).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') out.push_back('\\');
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    out.push_back(ch);
  }
  out.push_back('"');
  return out;
}

std::string point(const Point2& p) {
  std::string out = "[";
  out.append(to_exact_text(p.x)).append(", ").append(to_exact_text(p.y)).push_back(']');
  return out;
}

}  // namespace

std::string imported_scene_text(const ImportedScene& scene, const std::string& source) {
  std::ostringstream out;
  out << "# Imported by cagecheck import from " << source << ".\n";
  for (const std::string& note : scene.notes) out << "# " << note << "\n";
  if (!scene.object_element.empty()) out << "# object: " << scene.object_element << "\n";
  for (std::size_t i = 0; i < scene.obstacle_elements.size(); ++i)
    out << "# obstacles[" << i << "]: " << scene.obstacle_elements[i] << "\n";
  out << "version: 1\n";
  if (!scene.name.empty()) out << "name: " << quoted(scene.name) << "\n";
  if (scene.flatten_tolerance)
    out << "flatten_tolerance: " << to_exact_text(*scene.flatten_tolerance) << "\n";
  out << "object:\n  path: " << quoted(svg_path_text(scene.object)) << "\n";
  if (scene.reference) out << "  reference: " << point(*scene.reference) << "\n";
  out << "robots:" << (scene.robots.empty() ? " []" : "") << "\n";
  for (const Robot& r : scene.robots)
    out << "  - {center: " << point(r.center) << ", radius: " << to_exact_text(r.radius) << "}\n";
  if (!scene.obstacles.empty()) out << "obstacles:\n";
  for (const CurvedRegion& o : scene.obstacles)
    out << "  - path: " << quoted(svg_path_text(o)) << "\n";
  return out.str();
}

}  // namespace cagecheck
