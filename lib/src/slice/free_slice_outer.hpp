// The slice computation of free_slice.cpp with the outer bound's arrangement handed back, for
// callers that read the arrangement itself (pictures) and must not build it a second time.
#pragma once

#include <cagecheck/slice/free_slice.hpp>

#include "slice/cover_arrangement.hpp"

#include <optional>

namespace cagecheck::detail {

struct SliceWithArrangement {
  SliceReport report;
  /// The outer bound's (inscribed polygons') arrangement at the last resolution the report used.
  CoverArrangement outer;
};

/// compute_slice, keeping the outer bound's arrangement.
SliceWithArrangement compute_slice_keeping_outer(const Scene& scene, const ExactRotation& rotation,
                                                 const SliceOptions& options);

}  // namespace cagecheck::detail
