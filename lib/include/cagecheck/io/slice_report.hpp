// The slice report for people (text) and programs (JSON) (docs/cli.md).
#pragma once

#include <cagecheck/slice/free_slice.hpp>

#include <string>

namespace cagecheck {

/// The slice report as a JSON document (keys documented in docs/cli.md).
std::string slice_report_json(const SliceReport& report);

/// The slice report as text for people.
std::string slice_report_text(const SliceReport& report);

}  // namespace cagecheck
