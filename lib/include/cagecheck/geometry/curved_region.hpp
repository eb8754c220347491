// Regions bounded by curves (lines and Bezier curves with exact control points), and the
// polygons that provably lie inside and around them (docs/theory.md, "Curved outlines").
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <cstddef>
#include <string>
#include <variant>
#include <vector>

namespace cagecheck {

/// One piece of a boundary: a straight segment (2 control points), a quadratic Bezier curve
/// (3) or a cubic one (4), from its first control point to its last, all exact.
struct CurveSegment {
  std::vector<Point2> control;
  friend bool operator==(const CurveSegment&, const CurveSegment&) = default;
};

/// A closed boundary: each segment starts where the one before it ends, and the last ends where
/// the first starts.
struct ClosedCurve {
  std::vector<CurveSegment> segments;
  friend bool operator==(const ClosedCurve&, const ClosedCurve&) = default;
};

/// The points enclosed by an odd number of the curves (even-odd: an outline and its holes). The
/// curves must not cross or touch one another or themselves.
struct CurvedRegion {
  std::vector<ClosedCurve> curves;
  friend bool operator==(const CurvedRegion&, const CurvedRegion&) = default;
};

/// Every control point of the region's segments, in order (what bounds it: it lies in their
/// convex hull).
inline std::vector<Point2> control_points(const CurvedRegion& region) {
  std::vector<Point2> out;
  for (const ClosedCurve& c : region.curves)
    for (const CurveSegment& s : c.segments)
      out.insert(out.end(), s.control.begin(), s.control.end());
  return out;
}

/// Polygons on both sides of a curved region R: `inner` lies in R, R lies in `outer`, and every
/// point of either is within the tolerance of R's boundary or on the same side of it as in R
/// (docs/theory.md, "Curved outlines"). Each polygon's outer ring is counter-clockwise and its
/// holes clockwise.
struct RegionBounds {
  PolygonWithHoles inner;
  PolygonWithHoles outer;
  std::size_t pieces = 0;  ///< curve pieces after subdivision (lines counted once)
};

/// Why a region has no bounds: the curves cross, or a polygon falls apart or loses its
/// interior at every subdivision tried (a tolerance too coarse for a thin part).
struct RegionBoundsProblem {
  std::string message;
};

/// The inner and outer polygons of `region`, each within `tolerance` (> 0) of its boundary: every
/// Bezier curve is halved (exactly, de Casteljau) until its control points lie within half the
/// tolerance of its chord. `max_pieces` bounds the work.
std::variant<RegionBounds, RegionBoundsProblem> region_bounds(const CurvedRegion& region,
                                                              const Rational& tolerance,
                                                              std::size_t max_pieces = 200000);

/// The point of a Bezier segment (or line) at parameter t in [0, 1], exactly.
Point2 point_at(const CurveSegment& segment, const Rational& t);

}  // namespace cagecheck
