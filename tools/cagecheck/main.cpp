// The cagecheck command line (docs/cli.md): the subcommands of *_command.cpp, one parsed and
// run, its errors mapped to exit codes. It holds no geometry and no policy.
#include "command.hpp"
#include "exit_codes.hpp"
#include "output_file.hpp"
#include "usage_hint.hpp"

#include <cagecheck/io/scene_file.hpp>

#include <CLI/CLI.hpp>

#include <signal.h>
#include <unistd.h>

#include <iostream>
#include <vector>

using namespace cagecheck::cli;

namespace {

// Ctrl-C (docs/cli.md, "Exit codes"): a command over one scene stops at once with exit 130. Its
// outputs are written whole at the end (write_file_atomically holds the signal while it writes),
// so none is left half-written. The runs over many scenes (batch, crosscheck, verify-trajectory)
// catch it themselves to keep what they have (run_batch).
void stop_at_once(int) {
  static const char message[] = "\ncagecheck: interrupted (Ctrl-C); no more output written\n";
  const ssize_t ignored = write(STDERR_FILENO, message, sizeof message - 1);
  (void)ignored;
  _exit(kExitInterrupted);
}

// The subcommand named on the command line, empty when none is.
std::string chosen_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return {};
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == argv[1]) return argv[1];
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  struct sigaction interrupt {};
  interrupt.sa_handler = stop_at_once;
  sigaction(SIGINT, &interrupt, nullptr);
  CLI::App app{"cagecheck: exact verification of object closure (caging) by disc robots"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("cagecheck ") + CAGECHECK_VERSION);
  const std::vector<Command> commands = {
      add_slice_command(app),     add_verify_command(app),
      add_margin_command(app),    add_energy_command(app),
      add_region_command(app),    add_validate_command(app),
      add_decentral_command(app), add_generate_command(app),
      add_batch_command(app),     add_crosscheck_command(app),
      add_render_command(app),    add_report_command(app),
      add_simulate_command(app),  add_verify_trajectory_command(app),
      add_check_command(app),     add_import_command(app)};
  // Every command's --help ends with its exit codes.
  for (const Command& c : commands) c.parser->footer(exit_codes_help(c.parser->get_name()));
  app.footer(
      "Exit codes depend on the command: cagecheck COMMAND --help lists them (docs/cli.md).");
  // An unknown command is named before anything else: with --help after it CLI11 would print
  // the top-level help and exit 0 (`cagecheck region --help`).
  if (argc >= 2 && argv[1][0] != '-') {
    if (const auto hint = usage_hint(app, argc, argv);
        hint && hint->rfind("unknown command", 0) == 0) {
      std::cerr << "cagecheck: " << *hint << "\n";
      return kExitUsage;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e) == 0 ? kExitOk : kExitUsage;  // help, version
    if (const auto hint = usage_hint(app, argc, argv)) {
      std::cerr << *hint << "\n";
      return kExitUsage;
    }
    // CLI11's words ("scene is required", an option's check), with the tool's prefix.
    const std::string command = chosen_command(app, argc, argv);
    std::cerr << "cagecheck" << (command.empty() ? "" : " " + command) << ": " << e.what()
              << "\n(cagecheck" << (command.empty() ? "" : " " + command)
              << " --help lists its options)\n";
    return kExitUsage;
  }
  try {
    for (const Command& c : commands) {
      if (*c.parser) return c.run();
    }
  } catch (const cagecheck::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error (please report it with the scene file): " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitUsage;
}
