// One option per enum of the library, its names written once (docs/cli.md): the option's text
// is checked against the names and stored as the enum.
#pragma once

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/decentral/decentralized.hpp>
#include <cagecheck/sim/simulate.hpp>

#include <CLI/CLI.hpp>

#include <string>

namespace cagecheck::cli {

/// --variant: sampled or min-width (the decentralized test's two variants).
CLI::Option* add_variant_option(CLI::App* command, DecentralVariant& variant,
                                const std::string& help);
/// --mode: certified or sampled.
CLI::Option* add_mode_option(CLI::App* command, VerifyMode& mode, const std::string& help);
/// --closure: exact (verify) or decentral.
CLI::Option* add_closure_option(CLI::App* command, ClosureTest& test, const std::string& help);

}  // namespace cagecheck::cli
