// libFuzzer target for the scene reader and its validation (issue 5, docs/testing.md): on any
// bytes, parse_scene either returns a valid scene or throws SceneError (a clean error with file,
// line, column and element); so does the reader of curved outlines (SVG path data), which must
// give every curved element at least one segment. Anything else — another exception, a crash, a
// leak, undefined behaviour, a hang — is a finding.
#include <cagecheck/io/scene_file.hpp>

#include "io/scene_node.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const cagecheck::Scene scene = cagecheck::parse_scene(text, "fuzz.yaml");
    // What validation promises (docs/scene-format.md): a polygon and positive radii.
    if (scene.object.outer.size() < 3) std::abort();
    for (const cagecheck::Robot& r : scene.robots) {
      if (r.radius <= 0) std::abort();
    }
  } catch (const cagecheck::SceneError& e) {
    if (std::string(e.what()).empty()) std::abort();  // a rejection must say why
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not a clean error: %s\n", e.what());
    std::abort();
  }
  try {
    const cagecheck::CurvedScene curved = cagecheck::detail::parse_curved_scene(text, "fuzz.yaml");
    const auto nonempty = [](const cagecheck::CurvedRegion& r) {
      for (const cagecheck::ClosedCurve& c : r.curves)
        if (c.segments.empty()) return false;
      return !r.curves.empty();
    };
    if (curved.object && !nonempty(*curved.object)) std::abort();
    if (curved.obstacles.size() != curved.scene.obstacles.size()) std::abort();
    for (const auto& o : curved.obstacles)
      if (o && !nonempty(*o)) std::abort();
  } catch (const cagecheck::SceneError& e) {
    if (std::string(e.what()).empty()) std::abort();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not a clean error (curved): %s\n", e.what());
    std::abort();
  }
  return 0;
}
