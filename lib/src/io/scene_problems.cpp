// `cagecheck check`'s problems (docs/cli.md): what the reader finds in a scene file, going on
// past an element it cannot read, then what verify would refuse, each at its place. Apart from
// the reader itself, which the fuzzer builds without the CGAL-heavy library this needs.
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/scene_file.hpp>

#include "io/scene_node.hpp"

#include <algorithm>

namespace cagecheck {
namespace {

// The node of `element` ("robots[2]", "obstacles[0]", "object"), or an undefined node.
YAML::Node element_node(const YAML::Node& root, const std::string& element) {
  const std::size_t bracket = element.find('[');
  const std::string key = element.substr(0, bracket);
  if (!root.IsMap() || !root[key]) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node node = root[key];
  if (bracket == std::string::npos) return node;
  const std::size_t index = std::stoul(element.substr(bracket + 1));
  if (!node.IsSequence() || index >= node.size()) return YAML::Node(YAML::NodeType::Undefined);
  return node[index];
}

SceneError problem_at(const std::string& file, const YAML::Node& root, const ElementProblem& p) {
  const YAML::Node node = element_node(root, p.element);
  const YAML::Mark mark = node.IsDefined() ? node.Mark() : root.Mark();
  return SceneError(file, mark.line + 1, mark.column + 1, p.element, p.message);
}

}  // namespace

std::vector<SceneError> scene_file_problems(const std::string& path) {
  YAML::Node root;
  CurvedScene curved;
  std::vector<SceneError> out = detail::reading_problems(path, root, curved);
  // What verify would refuse a scene for that reads well: only once nothing else is wrong (a
  // robot that did not read is not where the file puts it). Curved outlines: their polygons at
  // the default tolerance must exist, and the inner ones' overlaps are the curves' too.
  if (out.empty() && curved.has_curves()) {
    const auto flat = flatten(curved, default_flatten_tolerance(curved));
    if (const auto* p = std::get_if<FlattenProblem>(&flat)) {
      out.push_back(problem_at(path, root, ElementProblem{p->element, p->message}));
    } else {
      for (const ElementProblem& p : invalid_scene_elements(std::get<FlattenedScene>(flat).inner))
        out.push_back(problem_at(path, root, p));
    }
  } else if (out.empty()) {
    for (const ElementProblem& p : invalid_scene_elements(curved.scene))
      out.push_back(problem_at(path, root, p));
  }
  std::stable_sort(out.begin(), out.end(), [](const SceneError& a, const SceneError& b) {
    return std::pair(a.line(), a.column()) < std::pair(b.line(), b.column());
  });
  return out;
}

namespace {

std::optional<std::pair<int, int>> place_in(const YAML::Node& root, const std::string& element) {
  const YAML::Node node = element_node(root, element);
  if (!node.IsDefined()) return std::nullopt;
  return std::pair{node.Mark().line + 1, node.Mark().column + 1};
}

}  // namespace

std::optional<std::pair<int, int>> scene_element_place(const std::string& path,
                                                       const std::string& element) {
  try {
    return place_in(YAML::LoadFile(path), element);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<std::pair<int, int>> detail::scene_element_place_in(const std::string& text,
                                                                  const std::string& element) {
  try {
    return place_in(YAML::Load(text), element);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace cagecheck
