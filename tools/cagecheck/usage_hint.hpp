// Messages for misspelt commands and options ("did you mean ...?"), as the scene reader gives
// for misspelt keys. CLI11's own messages are kept for every other usage error.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace cagecheck::cli {

/// After a failed parse: a message naming an unknown command or option in `argv` and the
/// nearest known one, or nothing when every command and option is known.
std::optional<std::string> usage_hint(const CLI::App& app, int argc, const char* const* argv);

}  // namespace cagecheck::cli
