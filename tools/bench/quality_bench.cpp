// How long certified quality figures take (issue 21): `margin` (bracket within 5%) on rings of
// equal robots around a regular hexagon whose margin is known (half the shortfall of the widest
// gap against the hexagon's width), on the paper's scenes and the regression corpus; `energy`
// (bracket within 5%) on U-shaped wells whose escape energy is the wall's height, on the same
// corpus. Prints Markdown tables; run through tools/bench/run_benchmarks.sh.
#include <cagecheck/cagecheck.hpp>

#include "baseline_scenes.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace cagecheck;

std::string fmt(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string bound(const std::optional<Rational>& v) {
  return v ? fmt(to_double(*v), 4) : "-";
}

std::string width(const std::optional<Rational>& lo, const std::optional<Rational>& hi) {
  if (!lo || !hi || *hi <= 0) return "-";
  return fmt(100 * to_double((*hi - *lo) / *hi), 1) + "%";
}

// Half of the hexagon's width (sqrt 3, flat to flat) minus the widest gap between neighbouring
// discs: shrinking every robot by more, or moving the widest gap's two robots apart by more
// each, lets the hexagon through (it passes a gap exactly when the gap is at least its width).
double ring_margin(const Scene& s) {
  double widest = 0;
  const std::size_t n = s.robots.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Robot& a = s.robots[k];
    const Robot& b = s.robots[(k + 1) % n];
    widest = std::max(
        widest, std::hypot(to_double(a.center.x - b.center.x), to_double(a.center.y - b.center.y)) -
                    to_double(a.radius + b.radius));
  }
  return (std::sqrt(3.0) - widest) / 2;
}

// What held a bracket wide, in a few words, from the report's note.
std::string limit(const std::string& note) {
  if (note.find("stays below") != std::string::npos) return "lower bound held at a radius";
  if (note.find("no breaking perturbation") != std::string::npos) return "no breaking perturbation";
  if (note.find("time budget") != std::string::npos) return "time budget";
  if (note.find("not proven caged") != std::string::npos) return "not proven caged";
  if (note.find("touches the object at the start") != std::string::npos) return "touching";
  return "-";
}

void margin_row(const std::string& name, const Scene& s, const MarginOptions& o,
                std::optional<double> truth) {
  const MarginReport r = robustness_margin(s, o);
  std::string holds = "-";
  if (truth && r.lower && r.upper)
    holds = to_double(*r.lower) <= *truth && *truth <= to_double(*r.upper) ? "yes" : "**no**";
  // An escape has no margin: its clearance (robots grown) is the bracket then.
  const bool escape = r.clearance.has_value();
  const std::optional<Rational> lo = escape ? std::optional<Rational>(r.clearance->lower) : r.lower;
  const std::optional<Rational> hi = escape ? r.clearance->upper : r.upper;
  std::cout << "| " << name << " | " << s.robots.size() << " | " << verdict_name(r.verdict) << " | "
            << (escape ? "clearance" : "margin") << " | " << (truth ? fmt(*truth, 4) : "-") << " | "
            << bound(lo) << " | " << bound(hi) << " | " << width(lo, hi) << " | " << holds << " | "
            << limit(r.note) << " | " << r.verifies << " | " << fmt(r.seconds, 2) << " |\n";
  std::cerr << "margin " << name << ": " << fmt(r.seconds, 2) << " s\n";
}

void energy_row(const std::string& name, const Scene& s, const EnergyOptions& o,
                std::optional<double> truth) {
  const EnergyReport r = escape_energy(s, o);
  std::string result = r.infinite ? "infinite" : r.zero ? "0" : "";
  std::string holds = "-";
  if (truth && r.lower && r.upper)
    holds = to_double(*r.lower) <= *truth && *truth <= to_double(*r.upper) ? "yes" : "**no**";
  std::cout << "| " << name << " | " << verdict_name(r.verdict) << " | "
            << (truth ? fmt(*truth, 3) : "-") << " | " << (result.empty() ? bound(r.lower) : result)
            << " | " << (result.empty() ? bound(r.upper) : result) << " | "
            << (result.empty() ? width(r.lower, r.upper) : "-") << " | " << holds << " | "
            << r.verifies << " | " << fmt(r.seconds, 2) << " |\n";
  std::cerr << "energy " << name << ": " << fmt(r.seconds, 2) << " s\n";
}

// A unit square resting in a U of walls `height` high, 1 thick, 4 apart: E* = height.
Scene well(const std::string& height) {
  std::ostringstream y;
  y << "object:\n  vertices: [[-0.5, 0], [0.5, 0], [0.5, 1], [-0.5, 1]]\nrobots: []\nobstacles:\n"
    << "  - vertices: [[-3, -1], [3, -1], [3, 0], [-3, 0]]\n"
    << "  - vertices: [[-3, 0], [-2, 0], [-2, " << height << "], [-3, " << height << "]]\n"
    << "  - vertices: [[2, 0], [3, 0], [3, " << height << "], [2, " << height << "]]\n";
  return parse_scene(y.str(), "well");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"quality benchmark (margin, energy): prints Markdown tables"};
  std::string data = "data";
  bool quick = false;
  app.add_option("--data", data, "The data directory");
  app.add_flag("--quick", quick, "rings of 4 and 8 only, no corpus");
  CLI11_PARSE(app, argc, argv);
  const MarginOptions mo;
  const EnergyOptions eo;

  std::cout << "### margin: certified robustness margin, bracket within 5%\n\n"
            << "`margin` at its defaults (tolerance 5%, 20 s per verify). Rings: a regular hexagon "
               "(width sqrt 3) in n robots of radius 1/2 whose gaps are 0.8 of its width "
               "(`hexagon_ring_scene(n, 0.8)`); the true margin is half the shortfall of the "
               "widest gap. Targets (issue 21): 1 s for four robots, 10 s for twenty. A scene "
               "that escapes has no margin: its row brackets the escape's clearance (every robot "
               "grown by the lower end still lets it out). `limit`: what kept a bracket wider "
               "than 5%, from the report's note.\n\n"
            << "| scene | robots | verdict | bracket | true value | lower | upper | width | holds "
               "it | limit | verifies | s |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<int> ns = {4, 6, 8, 12, 16, 20};
  if (quick) ns = {4, 8};
  for (int n : ns) {
    const Scene s = hexagon_ring_scene(n, 0.8);
    margin_row("hexagon ring", s, mo, ring_margin(s));
  }
  const std::vector<std::string> files =
      quick ? std::vector<std::string>{} : bench::corpus_files(data, {"paper", "regression"});
  for (const std::string& f : files)
    margin_row(bench::corpus_name(f), load_scene_file(f), mo, std::nullopt);

  std::cout << "\n### energy: certified escape energy, bracket within 5%\n\n"
            << "`energy` at its defaults (gravity (0, -1): energies are heights; tolerance 5%, 20 "
               "s per verify). Wells: a unit square resting in a U of walls H high, 1 thick, 4 "
               "apart: E* = H. EBCA-2D's published figure is about 180 s per problem on 6 cores "
               "(approximate).\n\n"
            << "| scene | verdict | true E* | lower | upper | width | holds it | verifies | s "
               "|\n|---|---|---|---|---|---|---|---|---|\n";
  for (const char* h : {"0.5", "1", "2", "4"})
    energy_row(std::string("well H = ") + h, well(h), eo, std::stod(h));
  for (const std::string& f : files)
    energy_row(bench::corpus_name(f), load_scene_file(f), eo, std::nullopt);
  return 0;
}
