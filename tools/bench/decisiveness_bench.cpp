// Decisiveness of certified `verify` (issue 3, item 6): a regular hexagon inside n = 3..20
// equally spaced equal robots, with the gap between neighbouring robots at a given ratio of the
// hexagon's width. Below 1 the hexagon is caged, above 1 it escapes; the closer to 1, the finer
// the arcs must get. Prints Markdown tables; run through tools/bench/run_benchmarks.sh.
#include <cagecheck/cagecheck.hpp>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace cagecheck;

std::string fmt(double v, int digits = 2) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"decisiveness benchmark: prints Markdown tables"};
  double time_limit = 60;
  bool quick = false;
  app.add_option("--time-limit", time_limit, "verify's time limit per scene (seconds)");
  app.add_flag("--quick", quick, "n = 3, 6 only, no margin search");
  CLI11_PARSE(app, argc, argv);

  std::cout << "### Decisiveness: regular hexagon in a ring of n robots\n\n";
  std::cout << "Gap between neighbouring robots as a ratio of the hexagon's width; expected: caged "
               "below 1, escapes above. Time limit "
            << time_limit << " s, default limits otherwise.\n\n";
  std::cout << "| n | 0.99: verdict | arcs | s | 1.01: verdict | arcs | s "
               "|\n|---|---|---|---|---|---|---|\n";
  std::vector<int> ns;
  for (int n = 3; n <= 20; ++n) ns.push_back(n);
  if (quick) ns = {3, 6};
  int wrong = 0;
  for (int n : ns) {
    VerifyOptions o;
    o.time_limit = time_limit;
    const VerifyReport in = verify(hexagon_ring_scene(n, 0.99), o);
    const VerifyReport out = verify(hexagon_ring_scene(n, 1.01), o);
    wrong += (in.verdict == Verdict::Escapes) + (out.verdict == Verdict::Caged);
    std::cout << "| " << n << " | " << verdict_name(in.verdict) << " | " << in.arcs << " | "
              << fmt(in.seconds) << " | " << verdict_name(out.verdict) << " | " << out.arcs << " | "
              << fmt(out.seconds) << " |\n";
    std::cerr << "n = " << n << ": " << verdict_name(in.verdict) << ", "
              << verdict_name(out.verdict) << "\n";
  }
  std::cout << "\nWrong verdicts (caged above 1 or escapes below 1): " << wrong << "\n";
  if (quick) return 0;

  std::cout << "\n### Smallest margin still decided\n\n";
  std::cout << "| n | ratio | verdict | arcs | disc corners | s |\n|---|---|---|---|---|---|\n";
  for (int n : {4, 8, 16}) {
    for (double margin : {0.005, 0.002, 0.001}) {
      for (double ratio : {1 - margin, 1 + margin}) {
        VerifyOptions o;
        o.time_limit = time_limit;
        const VerifyReport r = verify(hexagon_ring_scene(n, ratio), o);
        std::cout << "| " << n << " | " << fmt(ratio, 3) << " | " << verdict_name(r.verdict)
                  << " | " << r.arcs << " | " << r.disc_vertices << " | " << fmt(r.seconds)
                  << " |\n";
        std::cerr << "n = " << n << " ratio " << ratio << ": " << verdict_name(r.verdict) << "\n";
      }
    }
  }
  return 0;
}
