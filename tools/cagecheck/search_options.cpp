#include "search_options.hpp"
#include "option_checks.hpp"
#include "verify_option_set.hpp"

namespace cagecheck::cli {

void add_search_options(CLI::App* cmd, const SearchOptions& o) {
  cmd->add_option("--tolerance", o.tolerance, o.tolerance_help)
      ->capture_default_str()
      ->check(in_range(0.0, 1.0));
  cmd->add_option("--steps", o.steps, o.steps_help)->capture_default_str()->check(in_range(1, 60));
  cmd->add_option("--time-limit", o.verify.time_limit,
                  "verify's time limit per " + o.tried + " (seconds)")
      ->capture_default_str()
      ->check(above(0.0, 1e7));
  cmd->add_option("--max-arcs", o.verify.max_arcs, "verify's arc limit per " + o.arcs_tried)
      ->capture_default_str()
      ->check(in_range(4, 1 << 22));
  cmd->add_option("--budget", o.budget, "Seconds for the whole search")
      ->capture_default_str()
      ->check(above(0.0, 1e7));
  add_jobs_option(cmd, o.verify.jobs);
}

}  // namespace cagecheck::cli
