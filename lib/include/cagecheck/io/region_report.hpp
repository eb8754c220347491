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
/// A cell's task and outcome as one JSON line each (exact: the box as rational text, witnesses
/// as witness files write them), for runs over worker processes and clusters. The readers throw
/// std::runtime_error on text they did not write.
std::string region_task_json(const RegionCellTask& task);
RegionCellTask region_task_from_json(const std::string& line);
std::string region_outcome_json(const RegionCellOutcome& outcome);
RegionCellOutcome region_outcome_from_json(const std::string& line);

/// `scene`: the scene the region is of (robot K's radius, its place in the file).
std::string region_report_text(const RegionReport& report, const Scene& scene);

}  // namespace cagecheck
