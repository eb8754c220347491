// Benchmark against what researchers use instead (issue 7, item 1): certified `verify`, OMPL's
// RRT-Connect searching for an escape path, and a grid flood fill of (x, y, theta), side by side
// on the same scenes in one run. Prints Markdown tables for docs/benchmarks.md (through
// tools/bench/run_benchmarks.sh). Not a test: nothing here fails on timing.
#include "baseline_scenes.hpp"
#include "bench_numbers.hpp"
#include "grid_baseline.hpp"
#include "pose_checker.hpp"
#include "rrt_baseline.hpp"

#include <cagecheck/closure/verify.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace cagecheck;
using namespace cagecheck::bench;

// What found the escape verify reports, from its reason and arcs.
std::string found_by(const VerifyReport& r) {
  if (r.reason.find("sampling planner") != std::string::npos) return "sampling planner";
  if (r.reason.find("slides straight out") != std::string::npos) return "straight slide";
  if (r.reason.find("turns in place") != std::string::npos) return "turn, then slide";
  return "arc graph (" + std::to_string(r.arcs) + " arcs)";
}

struct Grid {
  int xy;
  int theta;
};

struct Row {
  std::string name;
  VerifyReport exact;
  double verify_seconds = 0;      // median over the runs
  double no_slide_seconds = 0;    // median over the runs, straight slides off (before them)
  double no_window_seconds = 0;   // median over the runs, cage window off (before it)
  double no_planner_seconds = 0;  // median over the runs, sampling planner off (before it)
  std::vector<RrtResult> rrt;
  std::vector<GridResult> grid;
  bool narrow = false;

  std::vector<double> rrt_found_seconds() const {
    std::vector<double> s;
    for (const RrtResult& r : rrt) {
      if (r.found) s.push_back(r.seconds);
    }
    return s;
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"verify against RRT-Connect (OMPL) and a grid flood fill"};
  std::string data = "data";
  double budget = 10;
  int runs = 5;
  int stars = 10;
  std::vector<std::string> grids{"32x36", "64x72", "128x144"};
  app.add_option("--data", data, "The repository's data/ directory")->capture_default_str();
  app.add_option("--budget", budget, "RRT-Connect's time budget per run (seconds)")
      ->capture_default_str();
  app.add_option("--runs", runs, "RRT-Connect runs per scene (seeds 1..N)")->capture_default_str();
  app.add_option("--stars", stars, "Generated star scenes (seed 1, #0..N-1)")
      ->capture_default_str();
  app.add_option("--grids", grids, "Grid resolutions XYxTHETA")->capture_default_str();
  bool quick = false;
  app.add_flag("--quick", quick, "Fewer scenes and runs, a 2 s budget (a smoke run)");
  CLI11_PARSE(app, argc, argv);
  if (quick) {
    budget = 2;
    runs = 2;
    stars = 2;
    grids = {"32x36"};
  }
  std::vector<Grid> grid_sizes;
  for (const std::string& g : grids) {
    Grid s{};
    if (std::sscanf(g.c_str(), "%dx%d", &s.xy, &s.theta) != 2 || s.xy < 4 || s.theta < 4) {
      std::cerr << "--grids: expected XYxTHETA, e.g. 64x72, found " << g << "\n";
      return 64;
    }
    grid_sizes.push_back(s);
  }

  std::vector<Row> rows;
  for (const NamedScene& ns : baseline_scenes(data, stars)) {
    Row row;
    row.name = ns.name;
    row.narrow = ns.name.rfind("narrow passage", 0) == 0;
    VerifyOptions options;
    options.time_limit = 60;
    // Verify runs as often as RRT-Connect and is reported by its median too (its first run in
    // a process pays for cold caches); with the straight slide and without it, side by side.
    std::vector<double> with, without, unwindowed;
    VerifyOptions before = options;
    before.straight_slides = false;
    VerifyOptions whole = options;
    whole.cage_window = false;
    VerifyOptions unplanned = options;
    unplanned.sampled_escapes = false;
    std::vector<double> proof_alone;
    for (int r = 1; r <= runs; ++r) {
      row.exact = verify(ns.scene, options);
      with.push_back(row.exact.seconds);
      // Each "before" where its table shows it: escapes without the slide, cages without the
      // window.
      if (row.exact.verdict == Verdict::Escapes)
        without.push_back(verify(ns.scene, before).seconds);
      if (row.exact.verdict == Verdict::Caged)
        unwindowed.push_back(verify(ns.scene, whole).seconds);
      proof_alone.push_back(verify(ns.scene, unplanned).seconds);
    }
    row.verify_seconds = median(with);
    row.no_slide_seconds = median(without);
    row.no_window_seconds = median(unwindowed);
    row.no_planner_seconds = median(proof_alone);
    const PoseChecker checker(ns.scene);
    for (int r = 1; r <= runs; ++r)
      row.rrt.push_back(rrt_connect_escape(checker, budget, static_cast<std::uint32_t>(r)));
    for (const Grid& g : grid_sizes) row.grid.push_back(grid_flood_fill(checker, g.xy, g.theta));
    std::cerr << ns.name << ": " << verdict_name(row.exact.verdict) << " "
              << fmt(row.verify_seconds) << " s; RRT-Connect " << row.rrt_found_seconds().size()
              << "/" << runs << "\n";
    rows.push_back(std::move(row));
  }

  std::cout << "### Certified verify against RRT-Connect (OMPL) on escapable scenes\n\n"
            << "RRT-Connect in SE(2) (OMPL "
            << "1.5, Debian), state validity by the floating-point "
            << "polygon-against-discs test of `tools/bench/pose_checker.cpp`, motions checked "
               "every 0.5% of the "
            << "space's extent, goal: the reference point beyond the escape radius (the threshold, "
               "or M + rho). "
            << runs << " runs per scene (seeds 1.." << runs << "), budget " << fmt(budget, 0)
            << " s each; time to "
            << "the first path, median over the runs that found one. Verify runs as often, "
               "reported by its median; "
            << "beside it, in the same run, verify without its straight-slide shortcut and without "
               "its sampling planner (as before each existed); `found by` says what found the "
               "escape verify reports.\n\n"
            << "| scene | verify | found by | verify s | without straight slide s | without "
               "sampling planner s | RRT-Connect found | RRT-Connect median s | RRT / verify |\n"
            << "|---|---|---|---|---|---|---|---|---|\n";
  std::vector<double> ratios, narrow_ratios;
  for (const Row& r : rows) {
    if (r.exact.verdict != Verdict::Escapes) continue;
    const auto found = r.rrt_found_seconds();
    const double m = median(found);
    const double ratio = found.empty() ? 0 : m / std::max(r.verify_seconds, 1e-6);
    if (!found.empty()) (r.narrow ? narrow_ratios : ratios).push_back(ratio);
    std::cout << "| " << r.name << " | escapes | " << found_by(r.exact) << " | "
              << fmt(r.verify_seconds, 4) << " | " << fmt(r.no_slide_seconds, 4) << " | "
              << fmt(r.no_planner_seconds, 4) << " | " << found.size() << "/" << r.rrt.size()
              << " | " << (found.empty() ? "none within " + fmt(budget, 0) + " s" : fmt(m, 4))
              << " | " << (found.empty() ? "-" : fmt(ratio, 1)) << " |\n";
  }
  std::vector<double> all = ratios;
  all.insert(all.end(), narrow_ratios.begin(), narrow_ratios.end());
  std::cout << "\nMedian of RRT-Connect time / verify time: narrow passages "
            << (narrow_ratios.empty() ? std::string("-") : fmt(median(narrow_ratios), 1))
            << ", all escapable scenes " << (all.empty() ? std::string("-") : fmt(median(all), 1))
            << " (targets: at least 10 and at least 1).\n\n";

  std::cout << "### Certified verify against RRT-Connect on caged scenes\n\n"
            << "Verify by its median over the runs; beside it, in the same run, verify without its "
               "cage window (whole "
            << "slices only, as before it existed) and without its sampling planner.\n\n"
            << "| scene | verify | verify s | without cage window s | without sampling planner s "
               "| verify / RRT budget | RRT-Connect found |\n"
            << "|---|---|---|---|---|---|---|\n";
  double worst_share = 0;
  for (const Row& r : rows) {
    if (r.exact.verdict != Verdict::Caged && r.exact.verdict != Verdict::Immobilized) continue;
    const double share = r.verify_seconds / budget;
    worst_share = std::max(worst_share, share);
    std::cout << "| " << r.name << " | " << verdict_name(r.exact.verdict) << " | "
              << fmt(r.verify_seconds) << " | " << fmt(r.no_window_seconds) << " | "
              << fmt(r.no_planner_seconds) << " | " << fmt(100 * share, 2) << "% | "
              << r.rrt_found_seconds().size() << "/" << r.rrt.size() << " (any found path "
              << "would be a false escape) |\n";
  }
  std::cout << "\nLargest share of the RRT-Connect budget that verify needed to prove a cage: "
            << fmt(100 * worst_share, 2) << "% (target: at most 1%).\n\n";

  std::cout << "### Grid flood fill of (x, y, theta)\n\nCells over the square of half-side 1.05 "
               "escape radius "
            << "about the start, free when the pose at the cell's centre is; flood fill over face "
               "neighbours from "
            << "the start's cell (theta wraps). `escapes` when a reached cell's centre is beyond "
               "the escape radius.\n\n"
            << "| scene | verify |";
  for (const Grid& g : grid_sizes)
    std::cout << " grid " << g.xy << "x" << g.xy << "x" << g.theta << " | s |";
  std::cout << "\n|---|---|";
  for (std::size_t i = 0; i < grid_sizes.size(); ++i) std::cout << "---|---|";
  std::cout << "\n";
  std::vector<int> wrong(grid_sizes.size(), 0);
  int decided = 0;
  for (const Row& r : rows) {
    const bool caged = proves_closure(r.exact.verdict);
    const bool escapes = r.exact.verdict == Verdict::Escapes;
    if (caged || escapes) ++decided;
    std::cout << "| " << r.name << " | " << verdict_name(r.exact.verdict) << " |";
    for (std::size_t i = 0; i < r.grid.size(); ++i) {
      const bool is_wrong = (caged && r.grid[i].escapes) || (escapes && !r.grid[i].escapes);
      if (is_wrong) ++wrong[i];
      std::cout << " " << (r.grid[i].escapes ? "escapes" : "caged") << (is_wrong ? " (wrong)" : "")
                << " | " << fmt(r.grid[i].seconds) << " |";
    }
    std::cout << "\n";
  }
  std::cout << "\nWrong grid verdicts against the certified ones (" << decided
            << " decided scenes):";
  for (std::size_t i = 0; i < grid_sizes.size(); ++i) {
    std::cout << (i ? ";" : "") << " " << grid_sizes[i].xy << "x" << grid_sizes[i].xy << "x"
              << grid_sizes[i].theta << ": " << wrong[i];
  }
  std::cout << ".\n";
  return 0;
}
