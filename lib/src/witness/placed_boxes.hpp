// Certified boxes of the object's triangles at a pose, made without placing the triangles
// exactly: the validator's culls need only the boxes, and most triangles are culled (a
// 300-triangle outline meets a robot with a few). Internal to the validator.
#pragma once

#include "geometry/certified_box.hpp"
#include "geometry/double_interval.hpp"

#include <cagecheck/geometry/rotation.hpp>

#include <vector>

namespace cagecheck::detail {

/// A point known within intervals of doubles.
struct EnclosedPoint {
  DoubleInterval x, y;
  static EnclosedPoint of(const Point2& p);
};

/// Boxes of the body-frame triangles whose corners `body` encloses, turned by `r` and moved by
/// `at`: each box holds its triangle placed exactly (R v + at for each corner v).
std::vector<CertifiedBox> placed_boxes(const std::vector<std::vector<EnclosedPoint>>& body,
                                       const ExactRotation& r, const Point2& at);

}  // namespace cagecheck::detail
