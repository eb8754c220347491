// The report of `cagecheck region` for people (text) and programs (JSON) (docs/cli.md).
#pragma once

#include <cagecheck/quality/caging_region.hpp>

#include <string>
#include <vector>

namespace cagecheck {

/// `{"region": {...}}`: the keys of docs/cli.md, the classes' cells merged into polygons.
std::string region_report_json(const RegionReport& report);
/// `{"regions": [...]}`: one `region` object each (`region --all`).
std::string regions_report_json(const std::vector<RegionReport>& reports);
/// `scene`: the scene the region is of (robot K's radius, its place in the file).
std::string region_report_text(const RegionReport& report, const Scene& scene);

}  // namespace cagecheck
