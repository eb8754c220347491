// One verify on two processes (VerifyOptions::jobs, issue 38 item 3): each scene verified on one
// process and on two, interleaved, best of a few runs, with whether the two reports (and
// witnesses) are the same but for the seconds; then margin and energy, once each; then how much a
// second, independent process slows the first on this machine (the ceiling of any split). Prints
// Markdown tables; run through tools/bench/run_benchmarks.sh.
#include <cagecheck/cagecheck.hpp>

#include "baseline_scenes.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace cagecheck;
using bench::hole_scene;

std::string fmt(double v, int digits = 2) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// What must not depend on the number of processes: the report without its seconds, the witness.
std::string untimed(const std::string& json_text) {
  nlohmann::json j = nlohmann::json::parse(json_text);
  j.erase("seconds");
  return j.dump();
}

std::string verify_text(const VerifyReport& r) {
  return untimed(verify_report_json(r)) + (r.witness ? witness_json(*r.witness) : "");
}

struct Case {
  std::string label;
  Scene scene;
  double bounds_tolerance;
};

// The paper's fig. 11 with every robot's radius set to `radius` (0.6 in the paper): near
// 0.5413 the cage is near its critical shrink.
Scene fig11_with_radius(const std::string& data, const char* radius) {
  Scene s = load_scene_file(data + "/paper/fig11-four-robots-closed.yaml");
  for (Robot& r : s.robots) r.radius = parse_exact_number(radius).value.value();
  return s;
}

void verify_table(const std::vector<Case>& cases, int runs) {
  std::cout << "| scene | verdict | arcs | 1 process s | 2 processes s | speed-up | same report |\n"
               "|---|---|---|---|---|---|---|\n";
  for (const Case& c : cases) {
    double best[2] = {1e300, 1e300};
    std::string text[2];
    VerifyReport last;
    for (int run = 0; run < runs; ++run) {
      for (int jobs = 1; jobs <= 2; ++jobs) {
        VerifyOptions o;
        o.bounds_tolerance = c.bounds_tolerance;
        o.jobs = jobs;
        const auto t0 = std::chrono::steady_clock::now();
        last = verify(c.scene, o);
        best[jobs - 1] = std::min(best[jobs - 1], seconds_since(t0));
        text[jobs - 1] = verify_text(last);
      }
      if (best[0] > 10) break;  // long runs once
    }
    std::cout << "| " << c.label << " | " << verdict_name(last.verdict) << " | " << last.arcs
              << " | " << fmt(best[0]) << " | " << fmt(best[1]) << " | " << fmt(best[0] / best[1])
              << "x | " << (text[0] == text[1] ? "yes" : "NO") << " |\n";
    std::cerr << c.label << ": " << fmt(best[0]) << " s, " << fmt(best[1]) << " s\n";
  }
}

void search_table(const std::string& data) {
  std::cout << "\n| search | scene | verifies | 1 process s | 2 processes s | speed-up | same "
               "report |\n|---|---|---|---|---|---|---|\n";
  const Scene fig11 = load_scene_file(data + "/paper/fig11-four-robots-closed.yaml");
  std::string text[2];
  double took[2] = {0, 0};
  int verifies = 0;
  for (int jobs = 1; jobs <= 2; ++jobs) {
    // Its verifies ended by arcs, not by time (where a time limit ends one depends on speed, so
    // the bisection could go elsewhere on a faster run).
    MarginOptions o;
    o.verify.jobs = jobs;
    o.verify.max_arcs = 1024;
    o.verify.time_limit = 600;
    const MarginReport m = robustness_margin(fig11, o);
    took[jobs - 1] = m.seconds;
    verifies = m.verifies;
    text[jobs - 1] = untimed(margin_report_json(m, fig11));
  }
  std::cout << "| margin, verifies to 1024 arcs | paper/fig11-four-robots-closed.yaml | "
            << verifies << " | " << fmt(took[0]) << " | " << fmt(took[1]) << " | "
            << fmt(took[0] / took[1]) << "x | " << (text[0] == text[1] ? "yes" : "NO") << " |\n";
  const Scene ring = load_scene_file(data + "/regression/ring-seed1-39-turn-then-slide.yaml");
  for (int jobs = 1; jobs <= 2; ++jobs) {
    EnergyOptions o;
    o.verify.jobs = jobs;
    const EnergyReport e = escape_energy(ring, o);
    took[jobs - 1] = e.seconds;
    verifies = e.verifies;
    text[jobs - 1] = untimed(energy_report_json(e, std::nullopt));
  }
  std::cout << "| energy | regression/ring-seed1-39-turn-then-slide.yaml | " << verifies << " | "
            << fmt(took[0]) << " | " << fmt(took[1]) << " | " << fmt(took[0] / took[1]) << "x | "
            << (text[0] == text[1] ? "yes" : "NO") << " |\n";
}

// Two independent verifies of one process each, side by side (forked), against one alone.
void side_by_side(const Scene& scene) {
  VerifyOptions o;
  o.bounds_tolerance = 0.05;
  const auto t0 = std::chrono::steady_clock::now();
  verify(scene, o);
  const double alone = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    verify(scene, o);
    _exit(0);
  }
  verify(scene, o);
  const double mine = seconds_since(t1);
  int status = 0;
  waitpid(pid, &status, 0);
  const double both = seconds_since(t1);
  std::cout << "\nTwo independent single-process verifies of the hexagon in 8 robots at 0.999 side "
               "by side: "
            << fmt(mine) << " s and " << fmt(both) << " s (both done) against " << fmt(alone)
            << " s alone, each " << fmt(mine / alone) << "x as long: two processes on this "
            << "machine do " << fmt(2 * alone / both) << "x the work of one in this scene.\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"one verify on two processes: prints Markdown tables"};
  std::string data = "data";
  bool quick = false;
  app.add_option("--data", data, "the data directory");
  app.add_flag("--quick", quick, "the rings and the paper's scenes, one run each");
  CLI11_PARSE(app, argc, argv);
  std::cout << "### One verify on two processes\n\n"
               "`verify --jobs 2` against `--jobs 1` (docs/theory.md, \"Links on several "
               "processes\"), in one process, interleaved, best of "
            << (quick ? 1 : 3)
            << " runs (runs over 10 s once), at the CLI's defaults (bounds to 5%) unless the label "
               "says `bounds 1`. Same report: the JSON report and witness byte for byte but for "
               "the seconds.\n\n";
  std::vector<Case> cases;
  for (int n : {4, 8, 12, 16, 20})
    cases.push_back({"hexagon in " + std::to_string(n) + " robots at 0.999",
                     hexagon_ring_scene(n, 0.999), 0.05});
  cases.push_back({"paper/fig10-twenty-robots.yaml",
                   load_scene_file(data + "/paper/fig10-twenty-robots.yaml"), 0.05});
  cases.push_back({"paper/fig11-four-robots-closed.yaml",
                   load_scene_file(data + "/paper/fig11-four-robots-closed.yaml"), 0.05});
  if (!quick) {
    cases.push_back({"fig. 11, radii 0.5413 (near its critical shrink), bounds 1",
                     fig11_with_radius(data, "0.5413"), 1.0});
    cases.push_back(
        {"fig. 11, radii 0.5385 (escapes), bounds 1", fig11_with_radius(data, "0.5385"), 1.0});
    cases.push_back({"examples/sampling-misses-escape.yaml",
                     load_scene_file(data + "/examples/sampling-misses-escape.yaml"), 0.05});
    cases.push_back({"regression/keyhole-plate.yaml",
                     load_scene_file(data + "/regression/keyhole-plate.yaml"), 0.05});
    cases.push_back({"robot in a hole at 1.0001", hole_scene(1.0001), 0.05});
  }
  verify_table(cases, quick ? 1 : 3);
  if (!quick) search_table(data);
  side_by_side(hexagon_ring_scene(8, 0.999));
  return 0;
}
