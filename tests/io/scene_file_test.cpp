#include <cagecheck/io/scene_file.hpp>

#include <catch2/catch.hpp>

#include <string>

using cagecheck::parse_scene;
using cagecheck::Rational;
using cagecheck::SceneError;

namespace {

const char* kSquare = R"(object:
  vertices: [[0, 0], [2, 0], [2, 2], [0, 2]]
robots:
  - {center: [3, 1], radius: 0.5}
)";

// Parses `text` and returns the error it raises; fails the test if it raises none.
SceneError error_of(const std::string& text) {
  try {
    parse_scene(text, "scene.yaml");
  } catch (const SceneError& e) {
    return e;
  }
  FAIL("expected a SceneError for:\n" << text);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("a valid scene is read exactly", "[scene]") {
  const auto scene = parse_scene(R"(object:
  vertices: [[0, 0], [0.1, 0], ["1/3", 1e-3]]
  reference: ["1/10", 0]
robots:
  - {center: [1.5e-3, "-2/7"], radius: "1/3"}
threshold: 2.5
)",
                                 "s.yaml");
  REQUIRE(scene.object.outer.size() == 3);
  CHECK(scene.reference.x == Rational(1, 10));
  CHECK(scene.reference_given);
  CHECK(scene.robots.at(0).center.x == Rational(3, 2000));
  CHECK(scene.robots.at(0).center.y == Rational(-2, 7));
  CHECK(scene.robots.at(0).radius == Rational(1, 3));
  REQUIRE(scene.threshold);
  CHECK(*scene.threshold == Rational(5, 2));
}

TEST_CASE("JSON scenes are accepted", "[scene]") {
  const auto scene = parse_scene(
      R"({"object": {"vertices": [[0,0],[2,0],[2,2],[0,2]]}, "robots": [{"center": [3, 1], "radius": 0.5}], "threshold": ".inf"})",
      "s.json");
  CHECK(scene.robots.size() == 1);
  CHECK_FALSE(scene.threshold);
}

TEST_CASE("the default reference point is the area centroid with holes subtracted", "[scene]") {
  // An L-shape: squares [0,2]x[0,1] and [0,1]x[1,2]; centroid (5/6, 5/6).
  const auto l_shape = parse_scene(R"(object: {vertices: [[0,0],[2,0],[2,1],[1,1],[1,2],[0,2]]}
robots: []
)",
                                   "l.yaml");
  CHECK(l_shape.reference.x == Rational(5, 6));
  CHECK(l_shape.reference.y == Rational(5, 6));
  CHECK_FALSE(l_shape.reference_given);
  // A 4x4 square with an off-centre 2x2 hole at [1,3]x[0.5,2.5] is... centroid shifts away.
  const auto holed = parse_scene(R"(object:
  vertices: [[0,0],[4,0],[4,4],[0,4]]
  holes: [[[1,0.5],[3,0.5],[3,2.5],[1,2.5]]]
robots: []
)",
                                 "h.yaml");
  // (16*(2,2) - 4*(2,1.5)) / 12 = (2, 13/6)
  CHECK(holed.reference.x == Rational(2));
  CHECK(holed.reference.y == Rational(13, 6));
}

TEST_CASE("orientation is normalised and a repeated closing vertex is dropped", "[scene]") {
  const auto scene = parse_scene(R"(object:
  vertices: [[0,0],[0,2],[2,2],[2,0],[0,0]]
robots: []
)",
                                 "cw.yaml");
  REQUIRE(scene.object.outer.size() == 4);
  // Counter-clockwise after loading: positive shoelace sum.
  Rational twice_area = 0;
  const auto& ring = scene.object.outer;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto& p = ring[i];
    const auto& q = ring[(i + 1) % ring.size()];
    twice_area += p.x * q.y - q.x * p.y;
  }
  CHECK(twice_area == 8);
}

TEST_CASE("a scene with no robots is valid", "[scene]") {
  const auto scene = parse_scene(R"(object: {vertices: [[0,0],[1,0],[0,1]]}
robots: []
obstacles:
  - vertices: [[2,0],[3,0],[3,1]]
)",
                                 "o.yaml");
  CHECK(scene.robots.empty());
  CHECK(scene.obstacles.size() == 1);
}

struct BadCase {
  const char* what;
  std::string text;
  int line;
  int column;
  const char* element;
  const char* message_part;
};

TEST_CASE("every validation error names line, column and element", "[scene][errors]") {
  const std::vector<BadCase> cases = {
      {"YAML syntax", "object: [\n", 2, 1, "", "not valid YAML"},
      {"empty file", "", 1, 1, "", "empty"},
      {"top level not a map", "- 1\n- 2\n", 1, 1, "", "must be a mapping"},
      {"missing object", "robots: []\n", 1, 1, "", "missing required key 'object'"},
      {"missing robots", "object: {vertices: [[0,0],[1,0],[0,1]]}\n", 1, 1, "",
       "missing required key 'robots'"},
      {"unknown key with hint", std::string(kSquare) + "robts: []\n", 5, 1, "robts",
       "did you mean 'robots'"},
      {"duplicate key", std::string(kSquare) + "threshold: 1\nthreshold: 2\n", 6, 1, "threshold",
       "appears twice"},
      {"wrong type", "object: {vertices: 3}\nrobots: []\n", 1, 20, "object.vertices",
       "expected a list of vertices"},
      {"point of three numbers", "object: {vertices: [[0,0,0],[1,0],[0,1]]}\nrobots: []\n", 1, 21,
       "object.vertices[0]", "expected a point"},
      {"non-numeric", "object: {vertices: [[0,zero],[1,0],[0,1]]}\nrobots: []\n", 1, 24,
       "object.vertices[0][1]", "is not a number"},
      {"non-finite", "object: {vertices: [[0,.inf],[1,0],[0,1]]}\nrobots: []\n", 1, 24,
       "object.vertices[0][1]", "not a finite number"},
      {"zero radius",
       "object: {vertices: [[0,0],[1,0],[0,1]]}\nrobots:\n  - {center: [3, 1], radius: 0}\n", 3, 30,
       "robots[0].radius", "must be positive"},
      {"negative radius",
       "object: {vertices: [[0,0],[1,0],[0,1]]}\nrobots:\n  - {center: [3, 1], radius: -1/2}\n", 3,
       30, "robots[0].radius", "must be positive"},
      {"missing radius", "object: {vertices: [[0,0],[1,0],[0,1]]}\nrobots:\n  - {center: [3, 1]}\n",
       3, 5, "robots[0]", "missing required key 'radius'"},
      {"unknown robot key",
       "object: {vertices: [[0,0],[1,0],[0,1]]}\nrobots:\n  - {center: [3, 1], radius: 1, radis: "
       "2}\n",
       3, 33, "robots[0].radis", "did you mean 'radius'"},
      {"two distinct vertices", "object: {vertices: [[0,0],[1,0],[1,0],[0,0]]}\nrobots: []\n", 1,
       20, "object.vertices", "at least 3 distinct vertices"},
      {"zero area", "object: {vertices: [[0,0],[1,1],[2,2]]}\nrobots: []\n", 1, 20,
       "object.vertices", "zero area"},
      {"self-intersection",
       "object:\n  vertices:\n    - [0, 0]\n    - [2, 2]\n    - [2, 0]\n    - [0, 2]\nrobots: []\n",
       5, 7, "object.vertices[2]", "intersects itself"},
      {"hole outside",
       "object:\n  vertices: [[0,0],[4,0],[4,4],[0,4]]\n  holes: [[[5,5],[6,5],[6,6]]]\nrobots: "
       "[]\n",
       3, 11, "object.holes[0]", "outside the object's outer boundary"},
      {"hole touching the boundary",
       "object:\n  vertices: [[0,0],[4,0],[4,4],[0,4]]\n  holes: [[[0,1],[2,1],[2,2]]]\nrobots: "
       "[]\n",
       3, 11, "object.holes[0]", "touches or crosses"},
      {"holes overlapping",
       "object:\n  vertices: [[0,0],[9,0],[9,9],[0,9]]\n  holes:\n    - "
       "[[1,1],[5,1],[5,5],[1,5]]\n    - [[2,2],[3,2],[3,3],[2,3]]\nrobots: []\n",
       5, 7, "object.holes[1]", "overlaps or touches object.holes[0]"},
      {"obstacle self-intersection",
       "object: {vertices: [[0,0],[1,0],[0,1]]}\nrobots: []\nobstacles:\n  - vertices: "
       "[[5,0],[7,2],[7,0],[5,2]]\n",
       4, 28, "obstacles[0].vertices[2]", "intersects itself"},
      {"negative threshold", std::string(kSquare) + "threshold: -1\n", 5, 12, "threshold",
       "must be positive"},
      {"NaN threshold", std::string(kSquare) + "threshold: .nan\n", 5, 12, "threshold",
       "positive or .inf"},
      {"bad version", std::string("version: 2\n") + kSquare, 1, 10, "version",
       "unsupported scene format version 2"},
  };
  for (const BadCase& c : cases) {
    INFO(c.what << "\n" << c.text);
    const SceneError e = error_of(c.text);
    INFO(e.what());
    CHECK(e.file() == "scene.yaml");
    CHECK(e.line() == c.line);
    CHECK(e.column() == c.column);
    CHECK(e.element() == c.element);
    CHECK(e.message().find(c.message_part) != std::string::npos);
    CHECK(std::string(e.what()).rfind("scene.yaml:" + std::to_string(c.line) + ":", 0) == 0);
  }
}

TEST_CASE("a missing file is a clear error", "[scene][errors]") {
  try {
    cagecheck::load_scene_file("/nonexistent/scene.yaml");
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(e.file() == "/nonexistent/scene.yaml");
    CHECK(e.message().find("cannot open") != std::string::npos);
  }
}
