#include "baseline_scenes.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/scene/generate.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace cagecheck::bench {
namespace {

// A decimal with 4 places, read exactly: the scenes are what their text says.
Rational exact4(double v) {
  return *parse_exact_number(std::to_string(std::round(v * 1e4) / 1e4)).value;
}

Ring star(int vertices) {
  Ring ring;
  for (int k = 0; k < vertices; ++k) {
    const double a = 2 * M_PI * k / vertices;
    const double r = 1.0 + 0.3 * std::cos(5 * a);
    ring.push_back(Point2{exact4(r * std::cos(a)), exact4(r * std::sin(a))});
  }
  return ring;
}

}  // namespace

Scene hole_scene(double ratio) {
  char d[64];
  std::snprintf(d, sizeof d, "%.9f", ratio * std::sqrt(2.0) / 2);
  return parse_scene(std::string("object:\n  vertices: [[-3,-3],[3,-3],[3,3],[-3,3]]\n"
                                 "  holes: [[[-1,-1],[-1,1],[1,1],[1,-1]]]\n"
                                 "  reference: [0, 0]\n"
                                 "robots: [{center: [0, 0], radius: \"1/2\"}]\n"
                                 "threshold: ") +
                         d + "\n",
                     "hole.yaml");
}

namespace {

Scene ring_of(int robots, int vertices, bool spread) {
  Scene s;
  s.object.outer = star(vertices);
  s.reference = Point2{0, 0};
  s.reference_given = true;
  const double half_chord = std::sin(M_PI / robots);
  double radius = (2 * 1.35 * half_chord - 0.8) / (2 - 2 * half_chord);
  radius = std::max(radius, 0.1);
  double ring = 1.35 + radius;
  // Neighbours' centres 2 * ring * half_chord apart; spread: at least a 0.8 gap between discs.
  if (spread) ring = std::max(ring, (0.8 + 2 * radius) / (2 * half_chord));
  for (int k = 0; k < robots; ++k) {
    const double a = 2 * M_PI * k / robots + 0.05;
    s.robots.push_back(
        Robot{Point2{exact4(ring * std::cos(a)), exact4(ring * std::sin(a))}, exact4(radius)});
  }
  return s;
}

}  // namespace

Scene ring_scene(int robots, int vertices) {
  return ring_of(robots, vertices, false);
}

Scene spread_ring_scene(int robots, int vertices) {
  return ring_of(robots, vertices, true);
}

Scene narrow_passage(double margin) {
  // Slot half-width h = (1 + margin) / 2 (robot diameter 1), written with 6 decimals, exactly.
  char h[32];
  std::snprintf(h, sizeof h, "%.6f", (1 + margin) / 2);
  const std::string H(h);
  const std::string text =
      "object:\n  vertices: [[-2,-2],[2,-2],[2,-" + H + "],[1.5,-" + H +
      "],[1.5,-1.5],[-1.5,-1.5],[-1.5,1.5],[1.5,1.5],[1.5," + H + "],[2," + H +
      "],[2,2],[-2,2]]\n  reference: [0, 0]\nrobots:\n  - {center: [0, 0], radius: 0.5}\n";
  char name[64];
  std::snprintf(name, sizeof name, "narrow passage, slot %.0f%% wider than the robot",
                margin * 100);
  Scene s = parse_scene(text, name);
  s.name = name;
  return s;
}

std::vector<NamedScene> baseline_scenes(const std::string& data_dir, int star_scenes) {
  std::vector<NamedScene> out;
  for (const char* f : {"paper/fig10-twenty-robots.yaml", "paper/fig11-four-robots-searching.yaml",
                        "paper/fig11-four-robots-closed.yaml", "examples/bar-rotation-bounded.yaml",
                        "examples/bar-must-rotate-to-escape.yaml"}) {
    out.push_back({f, load_scene_file(data_dir + "/" + f)});
  }
  for (double m : {0.2, 0.05, 0.01}) {
    Scene s = narrow_passage(m);
    out.push_back({s.name, s});
  }
  for (int i = 0; i < star_scenes; ++i) {
    Scene s = generate_scene("star", 1, static_cast<std::uint64_t>(i));
    out.push_back({"star seed 1 #" + std::to_string(i), s});
  }
  // Generated escapes that the first partition does not decide (the sampling planner's ground):
  // an L/C/comb shape, a convex object among walls, a plate with a cavity about a fixed bar (a
  // keyhole) and a plate among thin bars.
  for (const auto& [family, index] : std::vector<std::pair<std::string, int>>{
           {"nonconvex", 2}, {"obstacles", 1}, {"thin", 8}, {"thin", 9}}) {
    Scene s = generate_scene(family, 1, static_cast<std::uint64_t>(index));
    out.push_back({family + " seed 1 #" + std::to_string(index), s});
  }
  return out;
}

std::vector<std::string> corpus_files(const std::string& data_dir,
                                      const std::vector<std::string>& dirs) {
  std::vector<std::string> out;
  for (const std::string& dir : dirs) {
    for (const auto& e :
         std::filesystem::directory_iterator(std::filesystem::path(data_dir) / dir)) {
      if (e.path().extension() == ".yaml" || e.path().extension() == ".json")
        out.push_back(e.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string corpus_name(const std::string& path) {
  const std::filesystem::path p(path);
  return p.parent_path().filename().string() + "/" + p.filename().string();
}

}  // namespace cagecheck::bench
