// Scaling of certified `verify` (issue 7, item 1): time and peak memory against robots (4 to
// 128), object vertices (8 to 512) and arcs, with the fitted growth exponent of each, and log-log
// plots (SVG). Each measurement runs in a child process of its own, so that its peak resident
// memory (getrusage of the child) is its own. Not a test: nothing here fails on timing.
#include "baseline_scenes.hpp"

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/scene/generate.hpp>

#include <CLI/CLI.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace cagecheck;

struct Measurement {
  double size = 0;
  std::string verdict;
  std::size_t arcs = 0;
  double seconds = 0;
  double peak_mib = 0;
};

// verify in a child process: the verdict, arcs and seconds come back through a pipe, the peak
// memory from wait4.
Measurement measure_once(const Scene& scene, const VerifyOptions& options, double size) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("pipe failed");
  const pid_t child = fork();
  if (child == 0) {
    close(fd[0]);
    const VerifyReport r = verify(scene, options);
    char line[256];
    const int n =
        std::snprintf(line, sizeof line, "%s %zu %.9f", verdict_name(r.verdict), r.arcs, r.seconds);
    if (write(fd[1], line, static_cast<std::size_t>(n)) != n) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  char buffer[256] = {};
  std::size_t got = 0;
  for (ssize_t k; (k = read(fd[0], buffer + got, sizeof buffer - 1 - got)) > 0;)
    got += static_cast<std::size_t>(k);
  close(fd[0]);
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  Measurement m;
  m.size = size;
  char verdict[32] = {};
  std::sscanf(buffer, "%31s %zu %lf", verdict, &m.arcs, &m.seconds);
  m.verdict = verdict;
  m.peak_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
  return m;
}

// The run with the median time of three, each in its own process: one run on this machine
// can take 40% longer than the next (its CPU speed varies), enough to bend a fitted exponent.
Measurement measure(const Scene& scene, const VerifyOptions& options, double size) {
  std::vector<Measurement> runs;
  for (int k = 0; k < 3; ++k) runs.push_back(measure_once(scene, options, size));
  std::sort(runs.begin(), runs.end(),
            [](const Measurement& a, const Measurement& b) { return a.seconds < b.seconds; });
  return runs[1];
}

// Least-squares slope of log(y) against log(x).
double slope(const std::vector<Measurement>& ms, bool memory) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(ms.size());
  for (const Measurement& m : ms) {
    const double x = std::log(m.size), y = std::log(memory ? m.peak_mib : m.seconds);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// The same fit for n log n at the same sizes: what "no worse than n log n" allows there.
double n_log_n_slope(const std::vector<Measurement>& ms) {
  std::vector<Measurement> reference = ms;
  for (Measurement& m : reference) m.seconds = m.size * std::log(m.size);
  return slope(reference, false);
}

std::string fmt(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// A log-log plot of seconds against size, with the n log n reference line through the first point.
void plot(const std::vector<Measurement>& ms, const std::string& xlabel, const std::string& file) {
  const double w = 420, h = 300, left = 60, bottom = 40, top = 20, right = 20;
  double xmin = 1e300, xmax = 0, ymin = 1e300, ymax = 0;
  for (const Measurement& m : ms) {
    xmin = std::min(xmin, m.size);
    xmax = std::max(xmax, m.size);
    ymin = std::min(ymin, m.seconds);
    ymax = std::max(ymax, m.seconds);
  }
  const double lx0 = std::log10(xmin), lx1 = std::log10(xmax);
  const double ly0 = std::floor(std::log10(std::max(ymin, 1e-4))),
               ly1 = std::ceil(std::log10(std::max(ymax, 1e-4)) + 1e-9);
  auto X = [&](double x) {
    return left + (std::log10(x) - lx0) / std::max(lx1 - lx0, 1e-9) * (w - left - right);
  };
  auto Y = [&](double y) {
    return h - bottom -
           (std::log10(std::max(y, 1e-4)) - ly0) / std::max(ly1 - ly0, 1e-9) * (h - top - bottom);
  };
  std::ofstream out(file);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" "
         "fill=\"#fff\"/>\n";
  out << "<path d=\"M" << left << " " << top << "V" << h - bottom << "H" << w - right
      << "\" fill=\"none\" stroke=\"#333\"/>\n";
  for (double e = ly0; e <= ly1 + 1e-9; e += 1) {
    const double y = Y(std::pow(10, e));
    out << "<text x=\"" << left - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
        << std::pow(10, e) << " s</text>"
        << "<path d=\"M" << left << " " << y << "H" << w - right << "\" stroke=\"#ddd\"/>\n";
  }
  for (const Measurement& m : ms) {
    out << "<text x=\"" << X(m.size) << "\" y=\"" << h - bottom + 14 << "\" text-anchor=\"middle\">"
        << m.size << "</text>\n";
  }
  out << "<text x=\"" << (left + w - right) / 2 << "\" y=\"" << h - 8
      << "\" text-anchor=\"middle\">" << xlabel << " (log scale)</text>\n";
  // n log n through the first point, for comparison.
  std::string ref, pts;
  const Measurement& f = ms.front();
  for (const Measurement& m : ms) {
    const double y = f.seconds * (m.size * std::log(m.size)) / (f.size * std::log(f.size));
    ref += (ref.empty() ? "M" : "L") + fmt(X(m.size), 1) + " " + fmt(Y(y), 1);
    pts += (pts.empty() ? "M" : "L") + fmt(X(m.size), 1) + " " + fmt(Y(m.seconds), 1);
  }
  out << "<path d=\"" << ref << "\" fill=\"none\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n";
  out << "<path d=\"" << pts << "\" fill=\"none\" stroke=\"#2a62b8\" stroke-width=\"2\"/>\n";
  for (const Measurement& m : ms)
    out << "<circle cx=\"" << X(m.size) << "\" cy=\"" << Y(m.seconds)
        << "\" r=\"3\" fill=\"#2a62b8\"/>\n";
  out << "<text x=\"" << left + 8 << "\" y=\"" << top + 10
      << "\" fill=\"#2a62b8\">certified verify</text>"
      << "<text x=\"" << left + 8 << "\" y=\"" << top + 24
      << "\" fill=\"#777\">n log n through the first point</text>\n</svg>\n";
}

void table(const std::string& title, const std::string& column,
           const std::vector<Measurement>& ms) {
  std::cout << "| " << column
            << " | verdict | arcs | seconds | peak MiB |\n|---|---|---|---|---|\n";
  for (const Measurement& m : ms) {
    std::cout << "| " << m.size << " | " << m.verdict << " | " << m.arcs << " | " << fmt(m.seconds)
              << " | " << fmt(m.peak_mib, 1) << " |\n";
  }
  std::cout << "\nFitted exponent (" << title << "): time " << fmt(slope(ms, false), 2)
            << ", peak memory " << fmt(slope(ms, true), 2)
            << " (n log n fitted at the same sizes: " << fmt(n_log_n_slope(ms), 2) << ")\n\n";
}

// Refinement near the critical margin with the settled slices' arrangements dropped (the
// default) and kept (VerifyOptions::drop_settled_slices): peak memory against the arcs the
// refinement ends with.
void settled_table(const VerifyOptions& options, bool quick) {
  struct Row {
    int robots;
    double ratio;
  };
  std::vector<Row> rows{{8, 0.99}, {8, 0.999}, {8, 0.9999}, {16, 0.999}, {16, 0.9999}};
  if (quick) rows = {{4, 0.99}, {4, 0.999}};
  std::cout << "Refinement near the critical margin: rings of equal robots around a regular "
               "hexagon (`hexagon_ring_scene`), gap/width as given, with the arrangements of "
               "settled slices dropped (the default) and kept (`VerifyOptions::"
               "drop_settled_slices = false`); median of three runs each:\n\n"
               "| robots | gap/width | verdict | arcs | seconds, dropped | peak MiB, dropped | "
               "seconds, kept | peak MiB, kept |\n|---|---|---|---|---|---|---|---|\n";
  std::vector<Measurement> dropped_by_arcs, kept_by_arcs;
  for (const Row& row : rows) {
    const Scene scene = hexagon_ring_scene(row.robots, row.ratio);
    VerifyOptions keep = options;
    keep.drop_settled_slices = false;
    Measurement dropped = measure(scene, options, 0);
    Measurement kept = measure(scene, keep, 0);
    std::cerr << "settled " << row.robots << " " << row.ratio << ": " << dropped.peak_mib << " / "
              << kept.peak_mib << " MiB\n";
    std::cout << "| " << row.robots << " | " << row.ratio << " | " << dropped.verdict << " | "
              << dropped.arcs << " | " << fmt(dropped.seconds) << " | " << fmt(dropped.peak_mib, 1)
              << " | " << fmt(kept.seconds) << " | " << fmt(kept.peak_mib, 1) << " |\n";
    if (row.robots == rows.front().robots) {
      dropped.size = kept.size = static_cast<double>(dropped.arcs);
      dropped_by_arcs.push_back(dropped);
      kept_by_arcs.push_back(kept);
    }
  }
  std::cout << "\nFitted exponent of peak memory against the final arcs (" << rows.front().robots
            << " robots): dropped " << fmt(slope(dropped_by_arcs, true), 2) << ", kept "
            << fmt(slope(kept_by_arcs, true), 2) << "\n\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"scaling of certified verify: prints Markdown tables, writes SVG plots"};
  std::string plots;
  bool quick = false;
  double time_limit = 300;
  app.add_option("--plots", plots, "Directory for the SVG plots (none when empty)");
  app.add_option("--time-limit", time_limit, "verify's time limit per measurement")
      ->capture_default_str();
  app.add_flag("--quick", quick, "Small sizes only");
  bool settled_only = false;
  app.add_flag("--settled", settled_only, "Only the table of settled slices dropped against kept");
  CLI11_PARSE(app, argc, argv);
  VerifyOptions options;
  options.time_limit = time_limit;
  if (settled_only) {
    settled_table(options, quick);
    return 0;
  }

  std::vector<int> robots{4, 8, 16, 32, 64, 128}, vertices{8, 16, 32, 64, 128, 256, 512},
      arcs{32, 64, 128, 256, 512};
  if (quick) {
    robots = {4, 8, 16};
    vertices = {8, 16, 32};
    arcs = {32, 64};
  }
  std::vector<Measurement> by_robots, by_spread_robots, by_vertices, by_arcs;
  for (int n : robots) {
    by_robots.push_back(measure(bench::ring_scene(n, 16), options, n));
    std::cerr << "robots " << n << ": " << by_robots.back().seconds << " s\n";
    by_spread_robots.push_back(measure(bench::spread_ring_scene(n, 16), options, n));
    std::cerr << "robots " << n << " (spread): " << by_spread_robots.back().seconds << " s\n";
  }
  for (int v : vertices) {
    by_vertices.push_back(measure(bench::ring_scene(8, v), options, v));
    std::cerr << "vertices " << v << ": " << by_vertices.back().seconds << " s\n";
  }
  for (int a : arcs) {
    VerifyOptions o = options;
    o.initial_arcs = a;
    by_arcs.push_back(measure(bench::ring_scene(8, 16), o, a));
    std::cerr << "arcs " << a << ": " << by_arcs.back().seconds << " s\n";
  }
  std::cout << "### Scaling\n\nRings of equal robots around a star-shaped object (`ring_scene` in "
            << "`tools/bench/baseline_scenes.cpp`), certified verify with default options; each "
               "measurement the median of three runs, each in its "
            << "own process (seconds and peak resident memory of the median run, jemalloc).\n\n";
  std::cout
      << "Robots, around a 16-vertex star, on a ring that stays clear of the star (from 64 robots "
         "on, "
         "neighbouring robots overlap: every robot's C-obstacle meets nearly every other's):\n\n";
  table("robots", "robots", by_robots);
  std::cout << "Robots, around a 16-vertex star, spread so that neighbours keep a gap of 0.8 "
               "(`spread_ring_scene`: from 16 "
               "robots on the ring widens where `ring_scene` would narrow the gaps):\n\n";
  table("robots, spread", "robots", by_spread_robots);
  std::cout << "Object vertices, 8 robots:\n\n";
  table("vertices", "vertices", by_vertices);
  std::cout << "Arcs (initial partition forced), 8 robots around a 16-vertex star:\n\n";
  table("arcs", "initial arcs", by_arcs);
  settled_table(options, quick);
  if (!plots.empty()) {
    plot(by_robots, "robots", plots + "/scaling-robots.svg");
    plot(by_spread_robots, "robots (spread)", plots + "/scaling-robots-spread.svg");
    plot(by_vertices, "object vertices", plots + "/scaling-vertices.svg");
    plot(by_arcs, "initial arcs", plots + "/scaling-arcs.svg");
    std::cout << "![time against robots](images/scaling-robots.svg) ![time against robots, "
                 "spread](images/scaling-robots-spread.svg) "
                 "![time against vertices](images/scaling-vertices.svg) "
                 "![time against arcs](images/scaling-arcs.svg)\n\n";
  }
  return 0;
}
