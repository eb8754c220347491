// The scene generator: reproducible, exact round trip, valid scenes (issue 4, item 3).
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/slice/free_slice.hpp>

#include <catch2/catch.hpp>

#include <set>

using namespace cagecheck;

namespace {

bool same_ring(const Ring& a, const Ring& b) {
  return a == b;
}

bool same_scene(const Scene& a, const Scene& b) {
  if (!same_ring(a.object.outer, b.object.outer) || a.object.holes.size() != b.object.holes.size())
    return false;
  for (std::size_t i = 0; i < a.object.holes.size(); ++i) {
    if (!same_ring(a.object.holes[i], b.object.holes[i])) return false;
  }
  if (!(a.reference == b.reference) || a.robots.size() != b.robots.size() ||
      a.obstacles.size() != b.obstacles.size())
    return false;
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    if (!(a.robots[i].center == b.robots[i].center) || a.robots[i].radius != b.robots[i].radius)
      return false;
  }
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    if (!same_ring(a.obstacles[i].vertices, b.obstacles[i].vertices)) return false;
  }
  return a.threshold == b.threshold;
}

}  // namespace

TEST_CASE("the same family, seed and index give the same scene text", "[generate]") {
  for (const std::string& family : generator_families()) {
    INFO(family);
    CHECK(scene_to_yaml(generate_scene(family, 7, 3)) ==
          scene_to_yaml(generate_scene(family, 7, 3)));
    CHECK(scene_to_yaml(generate_scene(family, 7, 3)) !=
          scene_to_yaml(generate_scene(family, 8, 3)));
    CHECK(scene_to_yaml(generate_scene(family, 7, 3)) !=
          scene_to_yaml(generate_scene(family, 7, 4)));
  }
}

TEST_CASE("generated scenes read back exactly and do not overlap the object", "[generate]") {
  for (const std::string& family : generator_families()) {
    for (std::uint64_t index = 0; index < 8; ++index) {
      INFO(family << " #" << index);
      const Scene scene = generate_scene(family, 1, index);
      const std::string text = scene_to_yaml(scene);
      const Scene back = parse_scene(text, "generated.yaml");
      CHECK(same_scene(scene, back));
      CHECK(compute_slice(back, identity_rotation(), SliceOptions{16, 16}).penetrations.empty());
      CHECK(back.robots.size() >= 2);
    }
  }
}

TEST_CASE("the families differ as documented", "[generate]") {
  CHECK_FALSE(generate_scene("holed", 1, 0).object.holes.empty());
  CHECK(generate_scene("ring", 1, 0).object.holes.empty());
  bool walls = false;
  for (std::uint64_t i = 0; i < 4; ++i)
    walls = walls || !generate_scene("obstacles", 1, i).obstacles.empty();
  CHECK(walls);
  std::set<Rational> radii;
  for (const Robot& r : generate_scene("mixed", 1, 0).robots) radii.insert(r.radius);
  CHECK(radii.size() > 1);
  CHECK_THROWS_AS(generate_scene("spiral", 1, 0), std::invalid_argument);
}

TEST_CASE("scene_to_yaml writes names with quotes and backslashes that read back", "[generate]") {
  Scene s = generate_scene("ring", 1, 0);
  s.name = R"(a "quoted" name \ with a backslash, step 3 (t = 0.30))";
  const Scene back = parse_scene(scene_to_yaml(s), "round trip");
  CHECK(back.name == s.name);
  CHECK(back.robots.size() == s.robots.size());
}
