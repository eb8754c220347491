// The report of `cagecheck energy` for people (text) and programs (JSON) (docs/cli.md).
#pragma once

#include <cagecheck/quality/escape_energy.hpp>

#include <string>

namespace cagecheck {

std::string energy_report_json(const EnergyReport& report, const std::optional<Rational>& mass);
std::string energy_report_text(const EnergyReport& report, const std::optional<Rational>& mass);

}  // namespace cagecheck
