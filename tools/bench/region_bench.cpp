// Where a certified caging region's time goes (issue 37, item 5): one region computed as
// caging_region computes it, in one process, each level of the quadtree timed apart and each
// level's time split by how its cells ended. Prints Markdown tables; tools/bench/region_bench.sh
// runs it after timing the CLI on 2 cores.
#include <cagecheck/cagecheck.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace cagecheck;
using Clock = std::chrono::steady_clock;

std::string fmt(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// One level of the quadtree: its cells, how they ended, its verifies and its time.
struct LevelFigures {
  int cells = 0, settled = 0, split = 0, verifies = 0;
  double seconds = 0;
  double seconds_by[5] = {0, 0, 0, 0, 0};  ///< caged, escapes, overlaps, undecided, split
};

struct RegionFigures {
  RegionReport report;
  std::vector<LevelFigures> levels;
};

// The region as caging_region computes it, a level at a time, each level timed.
RegionFigures measured_region(const Scene& scene, const RegionOptions& options) {
  RegionFigures f;
  RegionRun run(scene, options);
  for (std::vector<RegionCellTask> level = run.next_level(); !level.empty();
       level = run.next_level()) {
    LevelFigures lf;
    const Clock::time_point start = Clock::now();
    for (const RegionCellTask& task : level) {
      const Clock::time_point cell_start = Clock::now();
      const RegionCellOutcome o = run.classify(task);
      lf.seconds_by[o.split ? 4 : static_cast<int>(o.kind)] += seconds_since(cell_start);
      run.record(task, o);
      ++lf.cells;
      (o.split ? lf.split : lf.settled) += 1;
      lf.verifies += o.verifies;
    }
    lf.seconds = seconds_since(start);
    f.levels.push_back(lf);
  }
  f.report = run.finish();
  return f;
}

// h = `percent` of the object's diameter (the default resolution scaled: 1% is the default).
Rational resolution_at(const Scene& scene, std::size_t robot, double percent) {
  RegionOptions probe;
  probe.robot = robot;
  probe.time_budget = 0;
  const Rational one_percent = RegionRun(scene, probe).resolution();
  return one_percent *
         Rational(mpz_class(static_cast<long>(std::lround(percent * 1000))), mpz_class(1000));
}

void summary_row(const std::string& name, const RegionFigures& f) {
  const RegionReport& r = f.report;
  std::cout << "| " << name << " | " << r.cells.size() << " | " << r.verifies << " | "
            << fmt(r.area(RegionClass::Caged), 4) << " | " << fmt(r.area(RegionClass::Undecided), 4)
            << " | " << fmt(r.undecided_width(), 4) << " | " << fmt(r.seconds, 1) << " | "
            << (r.note.empty() ? "-" : r.note) << " |\n";
}

void summary_header() {
  std::cout << "| region | cells | verifies | caged area | undecided area | band width | s | "
               "limit |\n|---|---|---|---|---|---|---|---|\n";
}

void level_table(const std::string& name, const RegionFigures& f) {
  std::cout << "\n"
            << name << ", level by level:\n\n"
            << "| level | cells | settled | split | verifies | s | s in cells proven caged / "
               "escaping / undecided / split |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < f.levels.size(); ++i) {
    const LevelFigures& l = f.levels[i];
    std::cout << "| " << i << " | " << l.cells << " | " << l.settled << " | " << l.split << " | "
              << l.verifies << " | " << fmt(l.seconds, 2) << " | " << fmt(l.seconds_by[0], 1)
              << " / " << fmt(l.seconds_by[1], 1) << " / " << fmt(l.seconds_by[3], 1) << " / "
              << fmt(l.seconds_by[4], 1) << " |\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"A caging region level by level, in one process (issue 37)"};
  std::string scene_file = "data/paper/fig11-four-robots-closed.yaml";
  std::size_t robot = 0;
  double percent = 4, budget = 600;
  app.add_option("--scene", scene_file, "The scene (default: the paper's Fig. 11, closed)");
  app.add_option("--robot", robot, "Robot K");
  app.add_option("--percent", percent, "The resolution, in % of the object's diameter");
  app.add_option("--budget", budget, "Seconds for the region (the CLI's --budget)");
  CLI11_PARSE(app, argc, argv);

  const Scene scene = load_scene_file(scene_file);
  RegionOptions o;
  o.robot = robot;
  o.time_budget = budget;
  o.resolution = resolution_at(scene, robot, percent);
  const std::string name = scene_file + ", robot " + std::to_string(robot) + ", resolution " +
                           fmt(percent, 0) + "% (one process)";
  const RegionFigures f = measured_region(scene, o);
  summary_header();
  summary_row(name, f);
  level_table(name, f);
  return 0;
}
