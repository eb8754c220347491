// How tight a cage's bounds are, and what tightening them costs (issue 22, goal 2; issue 38,
// goals 1 and 5): every caged scene of data/examples, data/paper and data/regression, rings of
// equal robots around a hexagon at 0.97 and 0.999 of its width and the robot in a hole at 1.0001
// of its reach, verified with the proof's own bounds (--bounds-tolerance 1) and tightened to 5%
// (the CLI's default); the tightening's cost over the proof's, with its median and largest over
// the data. Prints Markdown tables; run through tools/bench/run_benchmarks.sh.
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

// Runs under a second are timed as the best of three (their times are a few hundredths).
VerifyReport run(const Scene& s, double tolerance) {
  VerifyOptions o;
  o.bounds_tolerance = tolerance;
  VerifyReport r = verify(s, o);
  for (int k = 0; k < 2 && r.seconds < 1; ++k)
    r.seconds = std::min(r.seconds, verify(s, o).seconds);
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The true largest displacement where it is known in closed form (the scenes' comments).
const std::map<std::string, double>& truths() {
  static const std::map<std::string, double> t{
      {"examples/annulus-robot-in-hole.yaml", std::sqrt(0.5)},
      {"examples/hexagonal-ring-robot-in-hole.yaml", 1 - 1 / std::sqrt(3.0)}};
  return t;
}

// One row; `costs` receives the tightening's cost against the proof's, (tightened - proof) /
// proof, when given.
void row(const std::string& name, const Scene& s, std::vector<double>* costs = nullptr) {
  const VerifyReport loose = run(s, 1);
  if (loose.verdict != Verdict::Caged || !loose.cage) return;
  const VerifyReport tight = run(s, 0.05);
  const CageBounds& l = *loose.cage;
  const auto truth = truths().find(name);
  std::cout << "| " << name << " | " << (truth == truths().end() ? "-" : fmt(truth->second, 4))
            << " | " << fmt(l.max_displacement_lower, 4) << "–" << fmt(l.max_displacement_upper, 4)
            << " | " << turns(l) << " | " << loose.arcs << " | " << fmt(loose.seconds, 2) << " | ";
  if (tight.verdict != Verdict::Caged || !tight.cage) {
    std::cout << verdict_name(tight.verdict) << " | | | | | | |\n";
    return;
  }
  const CageBounds& t = *tight.cage;
  const double cost = (tight.seconds - loose.seconds) / std::max(loose.seconds, 1e-3);
  if (costs) costs->push_back(cost);
  std::cout << fmt(t.max_displacement_lower, 4) << "–" << fmt(t.max_displacement_upper, 4) << " | "
            << turns(t) << " | " << (t.bounds_gap ? fmt(100 * *t.bounds_gap, 1) + "%" : "-")
            << " | " << tight.arcs << " | " << fmt(tight.seconds, 2) << " | " << fmt(cost, 1)
            << " | " << (t.bounds_note.empty() ? "" : t.bounds_note) << " |\n";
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
  std::cout
      << "### Bounds of a cage: as the proof leaves them, and tightened to 5%\n\n"
      << "`verify --bounds-tolerance 1` (the proof's own bounds: the library's default) "
         "against `verify` (tightened until each pair is within 5% of its upper end: the "
         "CLI's default), time limit 60 s. Displacement as lower–upper; orientations as "
         "the outer bound / what is proven reachable (full: a full turn). Every caged "
         "scene of `data/examples`, `data/paper`, `data/regression`, and a regular "
         "hexagon in rings of n robots (`hexagon_ring_scene(n, 0.97)`). True largest "
         "displacement where known in closed form. `cost`: the tightening's time over the proof's, "
         "(tightened s - proof s) / proof s (runs under a second timed as the best of three)."
         "\n\n";
  const std::string header =
      "| scene | true | proof: displacement | orientations | arcs | s | tightened: displacement "
      "| orientations | gap | arcs | s | cost | note |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::cout << header;
  std::vector<int> ns = {4, 8, 12, 16, 20};
  if (quick) ns = {4, 8};
  std::vector<double> c;
  for (int n : ns) row("hexagon ring n = " + std::to_string(n), hexagon_ring_scene(n, 0.97), &c);
  if (!quick) {
    for (const std::string& f : bench::corpus_files(data, {"examples", "paper", "regression"}))
      row(bench::corpus_name(f), load_scene_file(f), &c);
    if (!c.empty())
      std::cout << "\nTightening's cost over the proof's on these " << c.size()
                << " scenes: median " << fmt(median(c), 1) << ", largest "
                << fmt(*std::max_element(c.begin(), c.end()), 1) << ".\n";
  }
  std::cout << "\n#### Near the critical margin, at the defaults\n\n"
               "The same two runs of hexagon rings at 0.999 of the hexagon's width "
               "(`hexagon_ring_scene(n, 0.999)`) and the robot in a hole with a threshold 1.0001 "
               "times its reach.\n\n"
            << header;
  for (int n : ns)
    row("hexagon ring n = " + std::to_string(n) + " at 0.999", hexagon_ring_scene(n, 0.999));
  if (!quick) row("robot in a hole at 1.0001", bench::hole_scene(1.0001));
  return 0;
}
