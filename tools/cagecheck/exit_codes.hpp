// The CLI's exit codes (docs/cli.md) and the lines each command's --help ends with.
#pragma once

#include <string>

namespace cagecheck::cli {

constexpr int kExitOk = 0;
constexpr int kExitInvalidInput = 2;  ///< malformed or unreadable input, or an unwritable output
constexpr int kExitUsage = 64;
constexpr int kExitInterrupted = 130;  ///< Ctrl-C, for every command (128 + SIGINT)
constexpr int kExitInternal = 70;

/// The "Exit codes:" footer of `command`'s --help.
std::string exit_codes_help(const std::string& command);

}  // namespace cagecheck::cli
