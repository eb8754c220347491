// Scene format v1 (docs/scene-format.md): YAML or JSON, numbers read exactly from their text,
// every problem reported with file, line, column and the element's path.
#include <cagecheck/io/nearest_name.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/svg_path.hpp>
#include <cagecheck/scene/curved_scene.hpp>

#include "geometry/ring_geometry.hpp"
#include "io/file_kind.hpp"
#include "io/json_syntax.hpp"
#include "io/scene_node.hpp"
#include "io/text_file.hpp"
#include "scene/supported_range.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace cagecheck {

SceneError::SceneError(std::string file, int line, int column, std::string element,
                       std::string message)
    // Line 0: a problem with the file as a whole (it cannot be opened, is too large), no place.
    : std::runtime_error(
          file +
          (line > 0 ? ":" + std::to_string(line) + ":" + std::to_string(column) : std::string()) +
          ": " + (element.empty() ? std::string() : element + ": ") + message),
      file_(std::move(file)),
      line_(line),
      column_(column),
      element_(std::move(element)),
      message_(std::move(message)) {}

namespace {

// Size limits (docs/scene-format.md): beyond them a scene is refused up front rather than left
// to run for hours.
constexpr std::size_t kMaxRingVertices = 100000;
constexpr std::size_t kMaxRobots = 100000;
constexpr std::size_t kMaxObstacles = 10000;
constexpr std::size_t kMaxHoles = 10000;

bool is_positive_infinity(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!text.empty() && text.front() == '+') text.erase(0, 1);
  return text == ".inf" || text == "inf" || text == "infinity";
}

std::string kind_of(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "an undefined value";
  }
}

// A ring as read, with where each vertex stood in the file.
struct RingText {
  Ring vertices;
  std::vector<YAML::Mark> marks;
  YAML::Mark mark;
  std::string path;
};

class SceneReader {
 public:
  explicit SceneReader(std::string file, std::vector<SceneError>* collected = nullptr,
                       CurvedScene* curved = nullptr)
      : file_(std::move(file)), collected_(collected), curved_(curved) {}

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& path,
                         const std::string& message) const {
    const int line = mark.line >= 0 ? mark.line + 1 : 1;
    const int column = mark.column >= 0 ? mark.column + 1 : 1;
    throw SceneError(file_, line, column, path, message);
  }

  // Runs one element's reading: a problem ends the read, or, when collecting (`cagecheck check`:
  // every problem of the file), is kept and the next element is read. Whether it read.
  template <class Read>
  bool attempt(Read&& read) const {
    if (!collected_) {
      read();
      return true;
    }
    try {
      read();
      return true;
    } catch (const SceneError& e) {
      collected_->push_back(e);
      return false;
    }
  }

  // Another cagecheck file where a scene belongs: say what it is, not its first unknown key.
  void refuse_other_kind(const YAML::Node& root) {
    const auto kind = detail::file_kind(root);
    if (kind && *kind != detail::FileKind::Scene)
      fail(root.Mark(), "", detail::wrong_file_message(*kind, detail::FileKind::Scene));
  }

  Scene read(const YAML::Node& root) {
    if (root.IsNull())
      fail(root.Mark(), "", "the scene is empty: expected a mapping with 'object' and 'robots'");
    if (!root.IsMap()) fail(root.Mark(), "", "the scene must be a mapping, found " + kind_of(root));
    if (!root["object"]) refuse_other_kind(root);
    const auto keys = check_keys(root, "",
                                 {"version", "name", "description", "object", "robots", "obstacles",
                                  "threshold", "expected_verdict", "flatten_tolerance"});
    Scene scene;
    scene.source = file_;
    if (keys.count("version")) attempt([&] { read_version(root["version"]); });
    if (keys.count("name")) attempt([&] { scene.name = text(root["name"], "name"); });
    if (keys.count("description")) attempt([&] { (void)text(root["description"], "description"); });
    if (keys.count("expected_verdict"))
      attempt([&] { read_expected_verdict(root["expected_verdict"], scene); });
    if (!keys.count("object")) fail(root.Mark(), "", "missing required key 'object'");
    // Without the object, robots and obstacles are read but not checked against its extent.
    object_read_ = attempt([&] { read_object(root["object"], scene); });
    if (!keys.count("robots"))
      attempt([&] {
        fail(root.Mark(), "",
             "missing required key 'robots' (write 'robots: []' for a scene with obstacles only)");
      });
    if (keys.count("robots")) attempt([&] { read_robots(root["robots"], scene); });
    if (keys.count("obstacles")) attempt([&] { read_obstacles(root["obstacles"], scene); });
    if (keys.count("threshold")) attempt([&] { read_threshold(root["threshold"], scene); });
    if (keys.count("flatten_tolerance"))
      attempt([&] { read_flatten_tolerance(root["flatten_tolerance"]); });
    return scene;
  }

 private:
  std::string file_;
  std::vector<SceneError>* collected_;  // every problem, when `check` asks for all of them
  CurvedScene* curved_;                 // where curved outlines go; null: refused
  mutable bool object_read_ = true;

  void read_version(const YAML::Node& v) const {
    const Rational version = number(v, "version");
    if (version != 1)
      fail(v.Mark(), "version",
           "unsupported scene format version " + to_string(version) +
               " (this cagecheck reads version 1)");
  }

  void read_expected_verdict(const YAML::Node& v, Scene& scene) const {
    scene.expected_verdict = text(v, "expected_verdict");
    const std::vector<std::string> verdicts{"caged", "escapes", "invalid", "undecided",
                                            "immobilized"};
    if (std::find(verdicts.begin(), verdicts.end(), scene.expected_verdict) == verdicts.end()) {
      fail(v.Mark(), "expected_verdict",
           "expected one of caged, escapes, invalid, undecided, immobilized, found '" +
               scene.expected_verdict + "'");
    }
  }

  void read_threshold(const YAML::Node& t, Scene& scene) const {
    if (t.IsNull()) return;
    const ParsedNumber parsed = parse_number(t, "threshold");
    if (parsed.non_finite) {
      if (!is_positive_infinity(t.Scalar())) {
        fail(t.Mark(), "threshold",
             "the threshold must be positive or .inf, found '" + t.Scalar() + "'");
      }
      return;
    }
    if (*parsed.value <= 0)
      fail(t.Mark(), "threshold",
           "the threshold must be positive, found " + to_string(*parsed.value));
    if (const auto problem = detail::magnitude_problem(*parsed.value))
      fail(t.Mark(), "threshold", *problem);
    scene.threshold = *parsed.value;
  }

  // The curves' default flattening tolerance (docs/scene-format.md, "Curved outlines"); a
  // polygon-only command checks it and has no use for it.
  void read_flatten_tolerance(const YAML::Node& t) const {
    const Rational tolerance = number(t, "flatten_tolerance");
    if (tolerance <= 0)
      fail(t.Mark(), "flatten_tolerance",
           "the flattening tolerance must be positive, found " + to_string(tolerance));
    if (const auto problem = detail::magnitude_problem(tolerance))
      fail(t.Mark(), "flatten_tolerance", *problem);
    if (curved_) curved_->flatten_tolerance = tolerance;
  }

  std::set<std::string> check_keys(const YAML::Node& map, const std::string& path,
                                   const std::vector<std::string>& allowed) const {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar())
        fail(key.Mark(), path, "keys must be plain names, found " + kind_of(key));
      const std::string name = key.Scalar();
      const std::string where = path.empty() ? name : path + "." + name;
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        const auto near = nearest_name(name, allowed);
        // `radius: 1,5` in a flow mapping reads as `radius: 1` and a key `5`.
        const bool digits =
            !name.empty() && name.find_first_not_of("0123456789") == std::string::npos;
        const std::string hint =
            digits ? " (a decimal comma before it? numbers take a point: 1.5, not 1,5)"
            : near ? " (did you mean '" + *near + "'?)"
                   : "";
        std::string list;
        for (const std::string& candidate : allowed) list += (list.empty() ? "" : ", ") + candidate;
        attempt([&] {
          fail(key.Mark(), where, "unknown key '" + name + "'" + hint + "; allowed here: " + list);
        });
        continue;
      }
      if (!seen.insert(name).second)
        attempt([&] { fail(key.Mark(), where, "key '" + name + "' appears twice"); });
    }
    return seen;
  }

  std::string text(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) fail(node.Mark(), path, "expected text, found " + kind_of(node));
    return node.Scalar();
  }

  ParsedNumber parse_number(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) fail(node.Mark(), path, "expected a number, found " + kind_of(node));
    ParsedNumber parsed = parse_exact_number(node.Scalar());
    if (!parsed.value && !parsed.non_finite) fail(node.Mark(), path, parsed.problem);
    return parsed;
  }

  Rational number(const YAML::Node& node, const std::string& path) const {
    const ParsedNumber parsed = parse_number(node, path);
    if (parsed.non_finite) fail(node.Mark(), path, parsed.problem);
    if (const auto problem = detail::magnitude_problem(*parsed.value))
      fail(node.Mark(), path, *problem);
    return *parsed.value;
  }

  Point2 point(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence() || node.size() != 2) {
      fail(node.Mark(), path,
           "expected a point [x, y], found " + kind_of(node) +
               (node.IsSequence() ? " of " + std::to_string(node.size()) + " items" : ""));
    }
    return Point2{number(node[0], path + "[0]"), number(node[1], path + "[1]")};
  }

  RingText ring(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence())
      fail(node.Mark(), path, "expected a list of vertices [[x, y], ...], found " + kind_of(node));
    if (node.size() > kMaxRingVertices) {
      fail(node.Mark(), path,
           "more than " + std::to_string(kMaxRingVertices) + " vertices (" +
               std::to_string(node.size()) + ")");
    }
    RingText out;
    out.mark = node.Mark();
    out.path = path;
    for (std::size_t i = 0; i < node.size(); ++i) {
      out.vertices.push_back(point(node[i], path + "[" + std::to_string(i) + "]"));
      out.marks.push_back(node[i].Mark());
    }
    return out;
  }

  // Validates a ring and returns it without repeated vertices, in the requested orientation.
  Ring simple_ring(const RingText& raw, bool ccw) const {
    // Keep, for each kept vertex, its index in the file so messages point at the right line.
    Ring kept;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < raw.vertices.size(); ++i) {
      if (kept.empty() || !(kept.back() == raw.vertices[i])) {
        kept.push_back(raw.vertices[i]);
        index.push_back(i);
      }
    }
    while (kept.size() > 1 && kept.front() == kept.back()) {
      kept.pop_back();
      index.pop_back();
    }
    if (const auto defect = geom::ring_defect(kept)) {
      using Kind = geom::RingDefect::Kind;
      if (defect->kind == Kind::SelfIntersection) {
        const auto n = kept.size();
        const std::size_t a = index[defect->first];
        const std::size_t a2 = index[(defect->first + 1) % n];
        const std::size_t b = index[defect->second];
        const std::size_t b2 = index[(defect->second + 1) % n];
        fail(raw.marks[b], raw.path + "[" + std::to_string(b) + "]",
             "the polygon intersects itself: its edge from vertex " + std::to_string(a) + " to " +
                 std::to_string(a2) + " touches its edge from vertex " + std::to_string(b) +
                 " to " + std::to_string(b2));
      }
      fail(raw.mark, raw.path, defect->describe());
    }
    return geom::oriented(kept, ccw);
  }

  // A curved outline: SVG path data, read exactly; a problem at its character in the file.
  CurvedRegion curved_region(const YAML::Node& node, const std::string& path) const {
    if (!curved_)
      fail(node.Mark(), path,
           "this command reads polygons ('vertices') only; curved outlines ('path') are read by "
           "verify, check, validate and render (load_curved_scene_file in the library)");
    const std::string data = text(node, path);
    auto parsed = parse_svg_path(data);
    if (auto* p = std::get_if<SvgPathProblem>(&parsed)) {
      // The scalar's mark is its first character, the quote of a quoted one ("!" tag); a place
      // on the same line is exact only for data without line breaks before it.
      YAML::Mark at = node.Mark();
      const bool quoted = node.Tag() == "!";
      if (data.find('\n') == std::string::npos)
        at.column += static_cast<int>(p->offset) + (quoted ? 1 : 0);
      fail(at, path, p->message + " (at character " + std::to_string(p->offset + 1) + ")");
    }
    return std::get<CurvedRegion>(parsed);
  }

  // The bounding box of points enclosing a region, counter-clockwise: it holds the region.
  static Ring control_box(const CurvedRegion& region) {
    const geom::BoundingBox b = geom::bounding_box(enclosing_points(region));
    return Ring{{b.xmin, b.ymin}, {b.xmax, b.ymin}, {b.xmax, b.ymax}, {b.xmin, b.ymax}};
  }

  void read_object(const YAML::Node& node, Scene& scene) const {
    if (!node.IsMap())
      fail(node.Mark(), "object", "expected a mapping with 'vertices', found " + kind_of(node));
    const auto keys =
        check_keys(node, "object", {"vertices", "path", "holes", "reference", "center_of_mass"});
    if (keys.count("path")) {
      if (keys.count("vertices"))
        fail(node["path"].Mark(), "object.path", "give either 'vertices' or 'path', not both");
      if (keys.count("holes"))
        fail(node["holes"].Mark(), "object.holes",
             "a curved object's holes are further subpaths of its 'path'");
      const CurvedRegion region = curved_region(node["path"], "object.path");
      curved_->object = region;
      scene.object.outer = control_box(region);  // for the range checks; replaced once flattened
      // Points on one line enclose nothing (and the placeholder box would have no centroid).
      if (geom::twice_signed_area(scene.object.outer) == 0)
        fail(node["path"].Mark(), "object.path",
             "the path encloses no area: its points lie on one line");
    } else {
      if (!keys.count("vertices")) fail(node.Mark(), "object", "missing required key 'vertices'");
      scene.object.outer = simple_ring(ring(node["vertices"], "object.vertices"), true);
    }
    if (keys.count("holes")) {
      const YAML::Node holes = node["holes"];
      if (!holes.IsSequence())
        fail(holes.Mark(), "object.holes", "expected a list of rings, found " + kind_of(holes));
      if (holes.size() > kMaxHoles)
        fail(holes.Mark(), "object.holes", "more than " + std::to_string(kMaxHoles) + " holes");
      std::vector<RingText> texts;
      for (std::size_t i = 0; i < holes.size(); ++i) {
        texts.push_back(ring(holes[i], "object.holes[" + std::to_string(i) + "]"));
        const Ring hole = simple_ring(texts.back(), false);
        if (const auto touch = geom::rings_touch(hole, scene.object.outer)) {
          fail(texts.back().mark, texts.back().path,
               "the hole touches or crosses the object's outer boundary");
        }
        if (geom::side_of_ring(hole.front(), scene.object.outer) != geom::Side::Inside) {
          fail(texts.back().mark, texts.back().path,
               "the hole lies outside the object's outer boundary");
        }
        for (std::size_t j = 0; j < scene.object.holes.size(); ++j) {
          const Ring& other = scene.object.holes[j];
          if (geom::rings_touch(hole, other) ||
              geom::side_of_ring(hole.front(), other) == geom::Side::Inside ||
              geom::side_of_ring(other.front(), hole) == geom::Side::Inside) {
            fail(texts.back().mark, texts.back().path,
                 "the hole overlaps or touches object.holes[" + std::to_string(j) + "]");
          }
        }
        scene.object.holes.push_back(hole);
      }
    }
    if (keys.count("reference")) {
      scene.reference = point(node["reference"], "object.reference");
      scene.reference_given = true;
    } else {
      scene.reference = geom::area_centroid(scene.object);
    }
    if (keys.count("center_of_mass"))
      scene.center_of_mass = point(node["center_of_mass"], "object.center_of_mass");
  }

  void read_robots(const YAML::Node& node, Scene& scene) const {
    if (node.IsNull()) return;
    if (!node.IsSequence())
      fail(node.Mark(), "robots", "expected a list of robots, found " + kind_of(node));
    if (node.size() > kMaxRobots)
      fail(node.Mark(), "robots", "more than " + std::to_string(kMaxRobots) + " robots");
    for (std::size_t i = 0; i < node.size(); ++i) attempt([&] { read_robot(node[i], i, scene); });
  }

  void read_robot(const YAML::Node& r, std::size_t i, Scene& scene) const {
    const std::string path = "robots[" + std::to_string(i) + "]";
    if (!r.IsMap())
      fail(r.Mark(), path, "expected {center: [x, y], radius: r}, found " + kind_of(r));
    const auto keys = check_keys(r, path, {"center", "radius"});
    if (!keys.count("center")) fail(r.Mark(), path, "missing required key 'center'");
    if (!keys.count("radius")) fail(r.Mark(), path, "missing required key 'radius'");
    Robot robot{point(r["center"], path + ".center"), number(r["radius"], path + ".radius")};
    if (robot.radius <= 0)
      fail(r["radius"].Mark(), path + ".radius",
           "the radius must be positive, found " + to_string(robot.radius));
    if (const auto problem =
            object_read_
                ? detail::robot_range_problem(robot, scene.reference, detail::object_extent(scene))
                : std::nullopt) {
      fail(r.Mark(), path, *problem);
    }
    scene.robots.push_back(robot);
  }

  void read_obstacles(const YAML::Node& node, Scene& scene) const {
    if (node.IsNull()) return;
    if (!node.IsSequence())
      fail(node.Mark(), "obstacles", "expected a list of obstacles, found " + kind_of(node));
    if (node.size() > kMaxObstacles)
      fail(node.Mark(), "obstacles", "more than " + std::to_string(kMaxObstacles) + " obstacles");
    for (std::size_t i = 0; i < node.size(); ++i)
      attempt([&] { read_obstacle(node[i], i, scene); });
  }

  void read_obstacle(const YAML::Node& o, std::size_t i, Scene& scene) const {
    const std::string path = "obstacles[" + std::to_string(i) + "]";
    if (!o.IsMap()) fail(o.Mark(), path, "expected {vertices: [[x, y], ...]}, found " + kind_of(o));
    const auto keys = check_keys(o, path, {"vertices", "path"});
    if (keys.count("path")) {
      if (keys.count("vertices"))
        fail(o["path"].Mark(), path + ".path", "give either 'vertices' or 'path', not both");
      const CurvedRegion region = curved_region(o["path"], path + ".path");
      curved_->obstacles.resize(scene.obstacles.size());
      curved_->obstacles.push_back(region);
      scene.obstacles.push_back(Obstacle{control_box(region)});
      return;
    }
    if (!keys.count("vertices")) fail(o.Mark(), path, "missing required key 'vertices'");
    const RingText vertices = ring(o["vertices"], path + ".vertices");
    const Rational extent = detail::object_extent(scene);
    for (std::size_t k = 0; object_read_ && k < vertices.vertices.size(); ++k) {
      if (const auto problem =
              detail::vertex_range_problem(vertices.vertices[k], scene.reference, extent)) {
        fail(vertices.marks[k], vertices.path + "[" + std::to_string(k) + "]", *problem);
      }
    }
    scene.obstacles.push_back(Obstacle{simple_ring(vertices, true)});
  }
};

}  // namespace

Scene detail::scene_from_node(const YAML::Node& node, const std::string& source) {
  try {
    return SceneReader(source).read(node);
  } catch (const YAML::Exception& e) {
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1, "", "unreadable scene: " + e.msg);
  }
}

namespace {

// The line and column of the first tab in the indentation of the lines up to `last_line`
// (1-based): yaml-cpp reports it as "illegal map value" or "illegal block entry" further on.
std::optional<std::pair<int, int>> tab_in_indentation(const std::string& text, int last_line) {
  int line = 1;
  for (std::size_t start = 0; start < text.size() && line <= last_line; ++line) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    for (std::size_t i = start; i < end && (text[i] == ' ' || text[i] == '\t'); ++i) {
      if (text[i] == '\t') return std::pair{line, static_cast<int>(i - start) + 1};
    }
    start = end + 1;
  }
  return std::nullopt;
}

}  // namespace

namespace {

// The YAML document of a scene's text, or SceneError where its syntax fails.
YAML::Node scene_document(const std::string& text, const std::string& source_name) {
  // A file named *.json must be JSON, not merely YAML that looks like it (a trailing comma).
  if (source_name.size() >= 5 && source_name.compare(source_name.size() - 5, 5, ".json") == 0) {
    if (const auto p = detail::json_syntax_problem(text)) {
      throw SceneError(source_name, p->line, p->column, "", "not valid JSON: " + p->message);
    }
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    if (const auto tab = tab_in_indentation(text, e.mark.line + 1)) {
      throw SceneError(source_name, tab->first, tab->second, "",
                       "a tab in the indentation: YAML indents with spaces only");
    }
    throw SceneError(source_name, e.mark.line + 1, e.mark.column + 1, "",
                     "not valid YAML or JSON: " + e.msg);
  }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source_name) {
  const YAML::Node root = scene_document(text, source_name);
  try {
    return SceneReader(source_name).read(root);
  } catch (const YAML::Exception& e) {
    // yaml-cpp raises for aliases to undefined anchors and similar oddities during traversal.
    throw SceneError(source_name, e.mark.line + 1, e.mark.column + 1, "",
                     "unreadable scene: " + e.msg);
  }
}

std::vector<SceneError> detail::reading_problems(const std::string& path, YAML::Node& root,
                                                 CurvedScene& curved) {
  std::vector<SceneError> out;
  try {
    root = scene_document(detail::read_text_file(path, "scene"), path);
    curved.scene = SceneReader(path, &out, &curved).read(root);
    curved.obstacles.resize(curved.scene.obstacles.size());
  } catch (const SceneError& e) {
    out.push_back(e);
  } catch (const YAML::Exception& e) {
    out.push_back(
        SceneError(path, e.mark.line + 1, e.mark.column + 1, "", "unreadable scene: " + e.msg));
  }
  return out;
}

Scene load_scene_file(const std::string& path) {
  return parse_scene(detail::read_text_file(path, "scene"), path);
}

CurvedScene detail::parse_curved_scene(const std::string& text, const std::string& source_name) {
  const YAML::Node root = scene_document(text, source_name);
  CurvedScene curved;
  try {
    curved.scene = SceneReader(source_name, nullptr, &curved).read(root);
  } catch (const YAML::Exception& e) {
    throw SceneError(source_name, e.mark.line + 1, e.mark.column + 1, "",
                     "unreadable scene: " + e.msg);
  }
  curved.obstacles.resize(curved.scene.obstacles.size());
  return curved;
}

}  // namespace cagecheck
