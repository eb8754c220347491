// The picture of a caging region (docs/rendering.md, "A caging region"): the world with robot
// K's cells coloured by class under the robots and the object; `region --svg` and `report`
// draw it.
#pragma once

#include <cagecheck/quality/caging_region.hpp>

#include <string>

namespace cagecheck {

/// The world at the object's pose over the region's box, each class's merged cells filled
/// (caged green, escapes red, overlaps grey, undecided yellow), the other robots and obstacles,
/// robot K dashed at its place in the file, the object, and a legend with each class's area.
/// `id_prefix` goes before every id (several pictures on one page).
std::string region_svg(const Scene& scene, const RegionReport& report,
                       const std::string& id_prefix = "");

}  // namespace cagecheck
