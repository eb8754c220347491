// The options of one verify run (docs/cli.md, `verify`), shared by `verify` and `batch`: the same
// names, ranges and defaults in both.
#pragma once

#include <cagecheck/closure/verify_options.hpp>

#include <CLI/CLI.hpp>

#include <string>

namespace cagecheck::cli {

/// Adds --threshold (its text into `threshold`, read by resolve_threshold), --mode, --slices,
/// --initial-arcs, --max-arcs, --time-limit, --disc-vertices, --max-disc-vertices and
/// --bounds-tolerance (0.05 by default, the CLI's: see VerifyOptions::bounds_tolerance).
void add_verify_options(CLI::App* cmd, VerifyOptions& options, std::string& threshold);

/// Adds --jobs: the processes of each verify (VerifyOptions::jobs), for the commands that run
/// one verify at a time (`batch` and `region` share scenes and cells out instead).
void add_jobs_option(CLI::App* cmd, int& jobs);

/// Reads the --threshold text into `options`; false (with `problem`) when it is no threshold.
bool resolve_threshold(const std::string& threshold, VerifyOptions& options, std::string& problem);

}  // namespace cagecheck::cli
