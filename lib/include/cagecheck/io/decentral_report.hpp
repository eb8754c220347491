// The decentralized test's report for people (text) and programs (JSON) (docs/cli.md).
#pragma once

#include <cagecheck/decentral/decentralized.hpp>

#include <string>

namespace cagecheck {

/// The decentralized test's report as JSON (docs/cli.md) and as text.
std::string decentral_report_json(const DecentralReport& report);
std::string decentral_report_text(const DecentralReport& report);

}  // namespace cagecheck
