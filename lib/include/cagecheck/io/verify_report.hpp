// The verify report for people (text) and programs (JSON) (docs/cli.md).
#pragma once

#include <cagecheck/closure/verify.hpp>

#include <string>

namespace cagecheck {

/// The verify report as a JSON document (keys documented in docs/cli.md: a contract).
std::string verify_report_json(const VerifyReport& report);

/// The verify report as text for people.
std::string verify_report_text(const VerifyReport& report);

}  // namespace cagecheck
