// How tight a cage's bounds are, and what tightening them costs (issue 22, goal 2): every caged
// scene of data/examples, data/paper and data/regression, and rings of equal robots around a
// hexagon, verified with the proof's own bounds (--bounds-tolerance 1) and tightened to 5% (the
// CLI's default). Prints a Markdown table; run through tools/bench/run_benchmarks.sh.
#include <cagecheck/cagecheck.hpp>

#include "baseline_scenes.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace cagecheck;

std::string fmt(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string degrees(double lo, double hi) {
  char b[64];
  std::snprintf(b, sizeof b, "[%.1f, %.1f]", lo * 180 / M_PI, hi * 180 / M_PI);
  return b;
}

std::string turns(const CageBounds& c) {
  std::string s = c.full_turn ? "full" : degrees(c.orientation_min, c.orientation_max);
  if (const auto& l = c.orientations_lower)
    s += " / " + (l->full_turn ? std::string("full") : degrees(l->min, l->max));
  return s;
}

VerifyReport run(const Scene& s, double tolerance) {
  VerifyOptions o;
  o.bounds_tolerance = tolerance;
  return verify(s, o);
}

// The true largest displacement where it is known in closed form (the scenes' comments).
const std::map<std::string, double>& truths() {
  static const std::map<std::string, double> t{
      {"examples/annulus-robot-in-hole.yaml", std::sqrt(0.5)},
      {"examples/hexagonal-ring-robot-in-hole.yaml", 1 - 1 / std::sqrt(3.0)}};
  return t;
}

void row(const std::string& name, const Scene& s) {
  const VerifyReport loose = run(s, 1);
  if (loose.verdict != Verdict::Caged || !loose.cage) return;
  const VerifyReport tight = run(s, 0.05);
  const CageBounds& l = *loose.cage;
  const auto truth = truths().find(name);
  std::cout << "| " << name << " | " << (truth == truths().end() ? "-" : fmt(truth->second, 4))
            << " | " << fmt(l.max_displacement_lower, 4) << "–" << fmt(l.max_displacement_upper, 4)
            << " | " << turns(l) << " | " << loose.arcs << " | " << fmt(loose.seconds, 2) << " | ";
  if (tight.verdict != Verdict::Caged || !tight.cage) {
    std::cout << verdict_name(tight.verdict) << " | | | | | |\n";
    return;
  }
  const CageBounds& t = *tight.cage;
  std::cout << fmt(t.max_displacement_lower, 4) << "–" << fmt(t.max_displacement_upper, 4) << " | "
            << turns(t) << " | " << (t.bounds_gap ? fmt(100 * *t.bounds_gap, 1) + "%" : "-")
            << " | " << tight.arcs << " | " << fmt(tight.seconds, 2) << " | "
            << (t.bounds_note.empty() ? "" : t.bounds_note) << " |\n";
  std::cerr << "bounds " << name << ": " << fmt(loose.seconds, 2) << " s, " << fmt(tight.seconds, 2)
            << " s\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bounds benchmark: a cage's bounds as proven and tightened to 5%"};
  std::string data = "data";
  bool quick = false;
  app.add_option("--data", data, "The data directory");
  app.add_flag("--quick", quick, "The rings of four and eight only");
  CLI11_PARSE(app, argc, argv);
  std::cout << "### Bounds of a cage: as the proof leaves them, and tightened to 5%\n\n"
            << "`verify --bounds-tolerance 1` (the proof's own bounds: the library's default) "
               "against `verify` (tightened until each pair is within 5% of its upper end: the "
               "CLI's default), time limit 60 s. Displacement as lower–upper; orientations as "
               "the outer bound / what is proven reachable (full: a full turn). Every caged "
               "scene of `data/examples`, `data/paper`, `data/regression`, and a regular "
               "hexagon in rings of n robots (`hexagon_ring_scene(n, 0.97)`). True largest "
               "displacement where known in closed form.\n\n"
            << "| scene | true | proof: displacement | orientations | arcs | s | tightened: "
               "displacement | orientations | gap | arcs | s | note |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<int> ns = {4, 8, 12, 16, 20};
  if (quick) ns = {4, 8};
  for (int n : ns) row("hexagon ring n = " + std::to_string(n), hexagon_ring_scene(n, 0.97));
  if (quick) return 0;
  for (const std::string& f : bench::corpus_files(data, {"examples", "paper", "regression"}))
    row(bench::corpus_name(f), load_scene_file(f));
  return 0;
}
