// The report of `cagecheck margin` for people (text) and programs (JSON) (docs/cli.md).
#pragma once

#include <cagecheck/quality/robustness_margin.hpp>

#include <string>

namespace cagecheck {

std::string margin_report_json(const MarginReport& report);
std::string margin_report_text(const MarginReport& report);

}  // namespace cagecheck
