#include "verify_option_set.hpp"

#include "enum_options.hpp"
#include "option_checks.hpp"
#include "threshold_option.hpp"

namespace cagecheck::cli {

void add_verify_options(CLI::App* cmd, VerifyOptions& o, std::string& threshold) {
  cmd->add_option("--threshold", threshold,
                  "Escape distance d (overrides the scene's; inf for infinity)");
  add_mode_option(cmd, o.mode, "certified (proofs) or sampled (the paper's Prop. 2 at samples)");
  cmd->add_option("--slices", o.slices, "Sampled mode: number of sample orientations")
      ->capture_default_str()
      ->check(in_range(2, 100000));
  cmd->add_option("--initial-arcs", o.initial_arcs, "Certified mode: arcs of the first partition")
      ->capture_default_str()
      ->check(in_range(4, 1 << 20));
  cmd->add_option("--max-arcs", o.max_arcs, "Certified mode: refinement stops at this many arcs")
      ->capture_default_str()
      ->check(in_range(4, 1 << 22));
  cmd->add_option("--time-limit", o.time_limit, "Seconds before answering undecided")
      ->capture_default_str()
      ->check(above(0.0, 1e7));
  cmd->add_option("--disc-vertices", o.disc_vertices, "Corners of the first disc polygons")
      ->capture_default_str()
      ->check(in_range(8, 1 << 16));
  cmd->add_option("--max-disc-vertices", o.max_disc_vertices,
                  "Disc polygons are refined up to this")
      ->capture_default_str()
      ->check(in_range(8, 1 << 16));
  o.bounds_tolerance = 0.05;
  cmd->add_option("--bounds-tolerance", o.bounds_tolerance,
                  "Certified mode, caged: refine until each pair of bounds (displacement, "
                  "orientations) is this close, relative to its upper end (1: as the proof left "
                  "them)")
      ->capture_default_str()
      ->check(in_range(0.0, 1.0));
}

void add_jobs_option(CLI::App* cmd, int& jobs) {
  cmd->add_option("--jobs", jobs,
                  "Processes a verify runs on (its arcs' slices and links shared out); the "
                  "report is the same whatever the number, but where a time limit ends it")
      ->capture_default_str()
      ->check(in_range(1, 256));
}

bool resolve_threshold(const std::string& threshold, VerifyOptions& options, std::string& problem) {
  if (threshold.empty()) return true;
  options.threshold = parse_threshold_option(threshold, problem);
  return options.threshold.has_value();
}

}  // namespace cagecheck::cli
