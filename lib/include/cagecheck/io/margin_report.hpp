// The report of `cagecheck margin` for people (text) and programs (JSON) (docs/cli.md).
#pragma once

#include <cagecheck/quality/robustness_margin.hpp>

#include <string>

namespace cagecheck {

/// `scene`: the scene measured (for the breaking perturbation as displacements).
std::string margin_report_json(const MarginReport& report, const Scene& scene);
std::string margin_report_text(const MarginReport& report);

}  // namespace cagecheck
