// The CLI's subcommands (docs/cli.md): each file *_command.cpp adds one to the application — its
// options and what runs it — and main.cpp only parses and dispatches.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace cagecheck::cli {

/// A subcommand: its parser, and the run that returns the exit code once it was chosen.
struct Command {
  CLI::App* parser = nullptr;
  std::function<int()> run;
};

Command add_slice_command(CLI::App& app);
Command add_verify_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_decentral_command(CLI::App& app);
Command add_generate_command(CLI::App& app);
Command add_crosscheck_command(CLI::App& app);
Command add_batch_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_report_command(CLI::App& app);
Command add_simulate_command(CLI::App& app);
Command add_verify_trajectory_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_margin_command(CLI::App& app);
Command add_energy_command(CLI::App& app);
Command add_region_command(CLI::App& app);
Command add_import_command(CLI::App& app);

}  // namespace cagecheck::cli
