// The options of the bisection searches (`margin`, `energy`): tolerance, steps, each verify's
// limits and the whole search's budget, with the same ranges and defaults in both.
#pragma once

#include <cagecheck/closure/verify_options.hpp>

#include <CLI/CLI.hpp>

#include <string>

namespace cagecheck::cli {

/// The search's fields the options write, and the words that differ between the commands.
struct SearchOptions {
  double& tolerance;
  int& steps;
  VerifyOptions& verify;
  double& budget;
  std::string tolerance_help;  ///< what --tolerance stops
  std::string steps_help;
  std::string tried;  ///< what each verify runs on: "scene tried", "ceiling tried"
  std::string arcs_tried;
};

void add_search_options(CLI::App* cmd, const SearchOptions& o);

}  // namespace cagecheck::cli
