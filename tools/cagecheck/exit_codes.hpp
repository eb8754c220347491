// The exit codes of each command, for its --help (the table in docs/cli.md says the same).
#pragma once

#include <string>

namespace cagecheck::cli {

/// "Exit codes:" and one line per code that `command` can return (codes 2, 64 and 70 included).
std::string exit_codes_help(const std::string& command);

}  // namespace cagecheck::cli
