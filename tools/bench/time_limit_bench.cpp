// How closely `verify` keeps its time limit (issue 18, item 8: a run used to check the clock only
// between slices and ended after 137 s on a 60 s limit). Large rings of robots around a
// star-shaped object, whose single slices take seconds to sweep, verified with limits of 1 to
// 30 s; the wall-clock time around verify() (stopping, freeing everything, reporting) against the
// limit. Prints a Markdown table; run through tools/bench/run_benchmarks.sh.
#include "baseline_scenes.hpp"

#include <cagecheck/closure/verify.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{"time-limit benchmark: prints a Markdown table"};
  bool quick = false;
  app.add_flag("--quick", quick, "Two scenes and limits only (a smoke run)");
  CLI11_PARSE(app, argc, argv);
  using namespace cagecheck;
  struct Case {
    int robots, vertices;
  };
  const std::vector<Case> cases =
      quick ? std::vector<Case>{{100, 64}, {400, 100}}
            : std::vector<Case>{{100, 64}, {400, 100}, {800, 200}, {1600, 200}};
  const std::vector<double> limits =
      quick ? std::vector<double>{1, 3} : std::vector<double>{1, 3, 10, 30};
  std::cout
      << "### Keeping the time limit\n\n"
      << "`tools/bench/time_limit_bench.cpp`: rings of n robots around a star of k vertices "
         "(`ring_scene`), certified verify with `--time-limit L`; wall-clock seconds around "
         "verify(), stopping and freeing included, and their ratio to the limit (a verdict "
         "reached before the limit ends sooner).\n\n"
      << "| n | k | limit (s) | verdict | seconds | seconds / limit |\n|---|---|---|---|---|---|\n";
  double worst = 0;
  for (const Case& c : cases) {
    const Scene scene = bench::ring_scene(c.robots, c.vertices);
    for (const double limit : limits) {
      VerifyOptions options;
      options.time_limit = limit;
      const auto t0 = std::chrono::steady_clock::now();
      const Verdict verdict = verify(scene, options).verdict;
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char line[160];
      std::snprintf(line, sizeof line, "| %d | %d | %.0f | %s | %.2f | %.3f |\n", c.robots,
                    c.vertices, limit, verdict_name(verdict), seconds, seconds / limit);
      std::cout << line << std::flush;
      if (verdict == Verdict::Undecided) worst = std::max(worst, seconds / limit);
    }
  }
  char summary[120];
  std::snprintf(summary, sizeof summary,
                "\nLargest ratio among the runs the limit stopped: %.3f.\n", worst);
  std::cout << summary;
}
