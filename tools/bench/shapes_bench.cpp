// The benchmark of real shapes (issue 39, item 3; docs/benchmarks.md, "Real shapes"): every
// scene of a folder (glyph outlines, tools/bench/glyph_scenes.py; ESICUP pieces,
// tools/bench/esicup_scenes.py) verified at the defaults, each cage attacked by RRT-Connect on
// the outer polygons (a path it finds there, validated exactly, would be a real escape of the
// curves and a wrong `caged`; a polygonal scene is its own outer polygons), each escape's time
// beside RRT-Connect's. Prints Markdown for docs/benchmarks.md; fails (exit 1) only on a
// wrong verdict or one that differs from the file's expected_verdict, never on timing.
#include "bench_numbers.hpp"
#include "pose_checker.hpp"
#include "rrt_baseline.hpp"
#include "rrt_witness.hpp"

#include <cagecheck/closure/curved_verify.hpp>
#include <cagecheck/io/scene_file.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace cagecheck;
using namespace cagecheck::bench;

struct Row {
  std::string name;
  VerifyReport report;
  double seconds = 0;             // the proof (VerifyOptions{}: bounds as the proof leaves them)
  double bounded_seconds = 0;     // `cagecheck verify`'s defaults: bounds tightened to 5%
  std::vector<double> rrt_found;  // seconds of the runs that found a path
  int rrt_runs = 0;
  bool contradicted = false;  // a validated RRT-Connect escape of a scene verify called caged
  bool expected_ok = true;
};

std::string decided_by(const VerifyReport& r) {
  if (!r.flattening || r.flattening->carried_by.empty()) return "-";
  return r.flattening->carried_by + " polygons (" +
         std::to_string(r.flattening->carried_by == "inner" ? r.flattening->inner_vertices
                                                            : r.flattening->outer_vertices) +
         " vertices)";
}

Row measure(const std::string& path, double budget, int runs) {
  Row row;
  row.name = std::filesystem::path(path).filename().string();
  const CurvedScene curved = load_curved_scene_file(path);
  const auto t0 = std::chrono::steady_clock::now();
  row.report = verify_curved(curved);
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  VerifyOptions bounded;
  bounded.bounds_tolerance = 0.05;
  row.bounded_seconds = verify_curved(curved, bounded).seconds;
  row.expected_ok = curved.scene.expected_verdict.empty() ||
                    curved.scene.expected_verdict == verdict_name(row.report.verdict);
  // RRT-Connect on the outer polygons: what it finds there the curved object can do too.
  const Scene& outer = curved.scene;  // the outer polygons at the default tolerance
  const PoseChecker checker(outer);
  for (int seed = 1; seed <= runs; ++seed) {
    const RrtResult r = rrt_connect_escape(checker, budget, static_cast<std::uint32_t>(seed));
    ++row.rrt_runs;
    if (r.found) row.rrt_found.push_back(r.seconds);
  }
  if (proves_closure(row.report.verdict) && !row.rrt_found.empty()) {
    // A path found with the floating-point test counts only once the exact validator accepts
    // it (clearance 0: the planner's own path).
    row.contradicted = rrt_escape_witness(outer, 0, budget, 1).has_value();
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"real shapes: curved scenes verified, cages attacked by RRT-Connect"};
  std::string data = "data";
  std::string dir = "benchmark/glyphs";
  double budget = 10;
  int runs = 3;
  app.add_option("--data", data, "The data directory");
  app.add_option("--dir", dir, "The folder of curved scenes under it");
  app.add_option("--budget", budget, "RRT-Connect's seconds per run");
  app.add_option("--runs", runs, "RRT-Connect runs per scene (seeds 1..N)");
  CLI11_PARSE(app, argc, argv);

  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(data) / dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::cerr << "shapes_bench: no scenes in " << (std::filesystem::path(data) / dir) << "\n";
    return 2;
  }
  std::vector<Row> rows;
  for (const std::string& f : files) {
    rows.push_back(measure(f, budget, runs));
    const Row& r = rows.back();
    std::cerr << r.name << ": " << verdict_name(r.report.verdict) << " " << fmt(r.seconds)
              << " s; RRT-Connect " << r.rrt_found.size() << "/" << r.rrt_runs << "\n";
  }

  std::cout << "| scene | verdict | decided by | verify s | with bounds to 5% s | arcs | "
               "RRT-Connect found | RRT-Connect median s |\n|---|---|---|---|---|---|---|---|\n";
  int caged = 0, escapes = 0, undecided = 0, wrong = 0, unexpected = 0;
  std::vector<double> times, bounded_times;
  for (const Row& r : rows) {
    const Verdict v = r.report.verdict;
    caged += proves_closure(v);
    escapes += v == Verdict::Escapes;
    undecided += v == Verdict::Undecided;
    wrong += r.contradicted;
    unexpected += !r.expected_ok;
    times.push_back(r.seconds);
    bounded_times.push_back(r.bounded_seconds);
    std::cout << "| " << r.name << " | " << verdict_name(v) << (r.contradicted ? " (WRONG)" : "")
              << " | " << decided_by(r.report) << " | " << fmt(r.seconds, 2) << " | "
              << fmt(r.bounded_seconds, 2) << " | " << r.report.arcs << " | " << r.rrt_found.size()
              << "/" << r.rrt_runs << " | "
              << (r.rrt_found.empty() ? std::string("-") : fmt(median(r.rrt_found), 3)) << " |\n";
  }
  std::cout << "\n"
            << rows.size() << " scenes: " << caged << " caged, " << escapes << " escapes, "
            << undecided << " undecided; verify median " << fmt(median(times), 2) << " s, worst "
            << fmt(*std::max_element(times.begin(), times.end()), 2)
            << " s (with bounds to 5%: median " << fmt(median(bounded_times), 2) << " s, worst "
            << fmt(*std::max_element(bounded_times.begin(), bounded_times.end()), 2)
            << " s); cages RRT-Connect escaped (validated): " << wrong
            << "; verdicts other than the file's expected_verdict: " << unexpected << "\n";
  return wrong == 0 && unexpected == 0 ? 0 : 1;
}
