// Decisiveness of certified `verify` (issue 3, item 6): a regular hexagon inside n = 3..20
// equally spaced equal robots, with the gap between neighbouring robots at a given ratio of the
// hexagon's width. Below 1 the hexagon is caged, above 1 it escapes; the closer to 1, the finer
// the arcs must get. Then (issue 22) a robot in a hole held by a threshold just above its reach,
// and walls with an opening just narrower than the object. Prints Markdown tables; run through
// tools/bench/run_benchmarks.sh (`--families`: those two alone).
#include <cagecheck/cagecheck.hpp>

#include "baseline_scenes.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace cagecheck;
using bench::hole_scene;

// A square of side 2 in a box of walls (inside [-3, 3]^2) whose right wall has an opening
// `ratio` times the square's width: it escapes when ratio >= 1.
Scene walls_scene(double ratio) {
  char half[64];
  std::snprintf(half, sizeof half, "%.9f", ratio);
  const std::string h = half;
  return parse_scene(
      "object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}\nrobots: []\n"
      "obstacles:\n"
      "  - {vertices: [[-4,-4],[-3,-4],[-3,4],[-4,4]]}\n"
      "  - {vertices: [[-3,3],[4,3],[4,4],[-3,4]]}\n"
      "  - {vertices: [[-3,-4],[4,-4],[4,-3],[-3,-3]]}\n"
      "  - {vertices: [[3," +
          h + "],[4," + h + "],[4,3],[3,3]]}\n" + "  - {vertices: [[3,-3],[4,-3],[4,-" + h +
          "],[3,-" + h + "]]}\n",
      "walls.yaml");
}

std::string fmt(double v, int digits = 2) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// Issue 22's other families: a robot in a hole held by a threshold just above (caged) or below
// (escapes) its reach, and walls whose opening is just narrower (caged) or wider than the object.
int families(double time_limit) {
  std::cout << "\n### Smallest margin decided: a robot in a hole, walls\n\n"
               "Hole: a threshold `ratio` times the reach (caged at 1 or above). Walls: an opening "
               "`ratio` times the square's width (caged below 1).\n\n"
               "| family | ratio | expected | verdict | arcs | s |\n|---|---|---|---|---|---|\n";
  for (double margin : {0.01, 0.001, 0.0001}) {
    for (double ratio : {1 - margin, 1 + margin}) {
      VerifyOptions o;
      o.time_limit = time_limit;
      const VerifyReport hole = verify(hole_scene(ratio), o);
      const VerifyReport walls = verify(walls_scene(ratio), o);
      std::cout << "| hole | " << fmt(ratio, 4) << " | " << (ratio > 1 ? "caged" : "escapes")
                << " | " << verdict_name(hole.verdict) << " | " << hole.arcs << " | "
                << fmt(hole.seconds) << " |\n";
      std::cout << "| walls | " << fmt(ratio, 4) << " | " << (ratio < 1 ? "caged" : "escapes")
                << " | " << verdict_name(walls.verdict) << " | " << walls.arcs << " | "
                << fmt(walls.seconds) << " |\n";
      std::cerr << "families ratio " << ratio << ": " << verdict_name(hole.verdict) << ", "
                << verdict_name(walls.verdict) << "\n";
    }
  }
  return 0;
}

}  // namespace

// The smallest gaps decided: hexagon rings of 4, 8 and 16 robots at 0.5% to 0.01% either side of
// the critical gap.
int smallest_margins(double time_limit) {
  std::cout << "### Smallest margin still decided\n\n";
  std::cout << "| n | ratio | verdict | arcs | disc corners | s |\n|---|---|---|---|---|---|\n";
  for (int n : {4, 8, 16}) {
    for (double margin : {0.005, 0.002, 0.001, 0.0001}) {
      for (double ratio : {1 - margin, 1 + margin}) {
        VerifyOptions o;
        o.time_limit = time_limit;
        const VerifyReport r = verify(hexagon_ring_scene(n, ratio), o);
        std::cout << "| " << n << " | " << fmt(ratio, 4) << " | " << verdict_name(r.verdict)
                  << " | " << r.arcs << " | " << r.disc_vertices << " | " << fmt(r.seconds)
                  << " |\n";
        std::cerr << "n = " << n << " ratio " << ratio << ": " << verdict_name(r.verdict) << "\n";
      }
    }
  }
  return 0;
}

// A regular polygon of `vertices` corners (circumradius 1, even count: its width is across flats,
// 2 cos(pi / k)) in a ring of `robots` robots of radius 1/2, the gap between neighbours `ratio`
// times the width; coordinates rounded to 6 decimals, as hexagon_ring_scene's.
Scene polygon_ring_scene(int robots, int vertices, double ratio) {
  const auto exact6 = [](double v) {
    Rational r(mpz_class(std::to_string(std::llround(v * 1e6))), mpz_class(1000000));
    r.canonicalize();
    return r;
  };
  Scene s;
  for (int k = 0; k < vertices; ++k) {
    const double a = 2 * M_PI * k / vertices;
    s.object.outer.push_back(Point2{exact6(std::cos(a)), exact6(std::sin(a))});
  }
  s.reference = Point2{0, 0};
  s.reference_given = true;
  const double width = 2 * std::cos(M_PI / vertices);
  const double ring = std::max((ratio * width + 1.0) / (2 * std::sin(M_PI / robots)), 1.51);
  for (int k = 0; k < robots; ++k) {
    const double a = 2 * M_PI * k / robots + 0.05;
    s.robots.push_back(
        Robot{Point2{exact6(ring * std::cos(a)), exact6(ring * std::sin(a))}, Rational(1, 2)});
  }
  return s;
}

// Issue 22's polygons of more vertices: rings of 4 and 16 robots around regular 16- and 64-gons
// at 0.1% and 0.01% either side of the critical gap.
int polygons(double time_limit) {
  std::cout << "### Smallest margin decided: polygons of 16 and 64 vertices\n\n";
  std::cout << "A regular k-gon (circumradius 1) in a ring of n robots of radius 1/2, the gap a "
               "ratio of its width across flats.\n\n";
  std::cout
      << "| k | n | ratio | verdict | arcs | disc corners | s |\n|---|---|---|---|---|---|---|\n";
  for (int k : {16, 64}) {
    for (int n : {4, 16}) {
      for (double ratio : {0.999, 1.001, 0.9999, 1.0001}) {
        VerifyOptions o;
        o.time_limit = time_limit;
        const VerifyReport r = verify(polygon_ring_scene(n, k, ratio), o);
        std::cout << "| " << k << " | " << n << " | " << fmt(ratio, 4) << " | "
                  << verdict_name(r.verdict) << " | " << r.arcs << " | " << r.disc_vertices << " | "
                  << fmt(r.seconds) << " |\n";
        std::cerr << "k = " << k << " n = " << n << " ratio " << ratio << ": "
                  << verdict_name(r.verdict) << "\n";
      }
    }
  }
  return 0;
}

int main(int argc, char** argv) {
  CLI::App app{"decisiveness benchmark: prints Markdown tables"};
  double time_limit = 60;
  bool quick = false;
  app.add_option("--time-limit", time_limit, "verify's time limit per scene (seconds)");
  app.add_flag("--quick", quick, "n = 3, 6 only, no margin search");
  bool families_only = false;
  app.add_flag("--families", families_only, "only the robot-in-a-hole and walls families");
  bool margins_only = false;
  app.add_flag("--margins", margins_only, "only the smallest margins of the hexagon rings");
  bool polygons_only = false;
  app.add_flag("--polygons", polygons_only, "only the rings around 16- and 64-gons");
  CLI11_PARSE(app, argc, argv);
  if (families_only) return families(time_limit);
  if (polygons_only) return polygons(time_limit);
  if (margins_only) return smallest_margins(time_limit);

  std::cout << "### Decisiveness: regular hexagon in a ring of n robots\n\n";
  std::cout << "Gap between neighbouring robots as a ratio of the hexagon's width; expected: caged "
               "below 1, escapes above. Time limit "
            << time_limit << " s, default limits otherwise.\n\n";
  std::cout << "| n | 0.99: verdict | arcs | s | 1.01: verdict | arcs | s "
               "|\n|---|---|---|---|---|---|---|\n";
  std::vector<int> ns;
  for (int n = 3; n <= 20; ++n) ns.push_back(n);
  if (quick) ns = {3, 6};
  int wrong = 0;
  for (int n : ns) {
    VerifyOptions o;
    o.time_limit = time_limit;
    const VerifyReport in = verify(hexagon_ring_scene(n, 0.99), o);
    const VerifyReport out = verify(hexagon_ring_scene(n, 1.01), o);
    wrong += (in.verdict == Verdict::Escapes) + (out.verdict == Verdict::Caged);
    std::cout << "| " << n << " | " << verdict_name(in.verdict) << " | " << in.arcs << " | "
              << fmt(in.seconds) << " | " << verdict_name(out.verdict) << " | " << out.arcs << " | "
              << fmt(out.seconds) << " |\n";
    std::cerr << "n = " << n << ": " << verdict_name(in.verdict) << ", "
              << verdict_name(out.verdict) << "\n";
  }
  std::cout << "\nWrong verdicts (caged above 1 or escapes below 1): " << wrong << "\n";
  if (quick) return 0;

  std::cout << "\n";
  return smallest_margins(time_limit);
}
