// Benchmark of `verify` (issue 3, item 8): time per verdict for the paper's scenarios and for
// rings of robots around star-shaped objects, certified against sampled mode at 360 slices in the
// same run, and how the cost grows with robots, vertices and arcs. Prints Markdown tables; run
// through tools/bench/run_benchmarks.sh, which writes docs/benchmarks.md. Not a test: nothing
// here fails on timing.
#include "baseline_scenes.hpp"

#include <cagecheck/cagecheck.hpp>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace cagecheck;
using cagecheck::bench::ring_scene;

struct Row {
  std::string name;
  VerifyReport certified;
  VerifyReport sampled;
};

std::string fmt(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

Row measure(const std::string& name, const Scene& scene, double time_limit) {
  VerifyOptions c;
  c.time_limit = time_limit;
  VerifyOptions s = c;
  s.mode = VerifyMode::Sampled;
  s.slices = 360;
  Row row{name, verify(scene, c), verify(scene, s)};
  std::cerr << name << ": " << verdict_name(row.certified.verdict) << " "
            << fmt(row.certified.seconds) << " s, sampled " << verdict_name(row.sampled.verdict)
            << " " << fmt(row.sampled.seconds) << " s\n";
  return row;
}

// Least-squares slope of log(time) against log(size).
double growth(const std::vector<double>& size, const std::vector<double>& seconds) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(size.size());
  for (std::size_t i = 0; i < size.size(); ++i) {
    const double x = std::log(size[i]), y = std::log(seconds[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"verify benchmark: prints Markdown tables"};
  std::string data_dir = "data";
  double time_limit = 120;
  bool quick = false;
  app.add_option("--data", data_dir, "The data/ directory");
  app.add_option("--time-limit", time_limit, "verify's time limit per scene (seconds)");
  app.add_flag("--quick", quick, "Small sizes only");
  CLI11_PARSE(app, argc, argv);

  std::vector<Row> rows;
  for (const char* f : {"paper/fig10-twenty-robots.yaml", "paper/fig11-four-robots-searching.yaml",
                        "paper/fig11-four-robots-closed.yaml"}) {
    const Scene scene = load_scene_file(data_dir + "/" + f);
    rows.push_back(measure(f, scene, time_limit));
  }
  std::vector<int> robot_counts{4, 20, 100};
  std::vector<int> vertex_counts{16, 64, 256};
  if (quick) {
    robot_counts = {4, 20};
    vertex_counts = {16, 64};
  }
  std::vector<double> by_robots_n, by_robots_t, by_vertices_n, by_vertices_t;
  for (int n : robot_counts) {
    for (int v : vertex_counts) {
      Row r = measure(
          "ring of " + std::to_string(n) + " around a " + std::to_string(v) + "-vertex star",
          ring_scene(n, v), time_limit);
      if (v == vertex_counts.front()) {
        by_robots_n.push_back(n);
        by_robots_t.push_back(r.certified.seconds);
      }
      if (n == robot_counts[1]) {
        by_vertices_n.push_back(v);
        by_vertices_t.push_back(r.certified.seconds);
      }
      rows.push_back(std::move(r));
    }
  }
  std::cout << "### Time per verdict\n\n";
  std::cout << "| scene | certified verdict | arcs | certified s | sampled (360) verdict | sampled "
               "s | certified / sampled |\n";
  std::cout << "|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    std::cout << "| " << r.name << " | " << verdict_name(r.certified.verdict) << " | "
              << r.certified.arcs << " | " << fmt(r.certified.seconds) << " | "
              << verdict_name(r.sampled.verdict) << " | " << fmt(r.sampled.seconds) << " | "
              << fmt(r.certified.seconds / std::max(1e-9, r.sampled.seconds), 2) << " |\n";
  }
  std::cout << "\n### Growth\n\n";
  std::cout << "Fitted exponent of certified time against size (least squares on log-log):\n\n";
  std::cout << "- robots (" << vertex_counts.front()
            << "-vertex star): " << fmt(growth(by_robots_n, by_robots_t), 2) << "\n";
  std::cout << "- object vertices (" << robot_counts[1]
            << " robots): " << fmt(growth(by_vertices_n, by_vertices_t), 2) << "\n";

  // Cost against arcs: the same scene, forced through more arcs.
  std::cout << "\n| initial arcs (fig10, certified) | arcs used | seconds |\n|---|---|---|\n";
  const Scene fig10 = load_scene_file(data_dir + "/paper/fig10-twenty-robots.yaml");
  std::vector<double> arcs_n, arcs_t;
  for (int a : {32, 64, 128, 256}) {
    VerifyOptions o;
    o.initial_arcs = a;
    o.time_limit = time_limit;
    const VerifyReport r = verify(fig10, o);
    arcs_n.push_back(static_cast<double>(r.arcs));
    arcs_t.push_back(r.seconds);
    std::cout << "| " << a << " | " << r.arcs << " | " << fmt(r.seconds) << " |\n";
  }
  std::cout << "\nFitted exponent against arcs: " << fmt(growth(arcs_n, arcs_t), 2) << "\n";
  return 0;
}
