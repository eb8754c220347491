// Regions bounded by curves (lines and Bezier curves with exact control points), and the
// polygons that provably lie inside and around them (docs/theory.md, "Curved outlines").
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace cagecheck {

/// An elliptical arc in SVG's endpoint form: radii, the x axis's rotation in degrees, and the
/// flags that pick one of the four arcs through its ends (SVG 1.1, section F.6). Radii too short
/// to reach from one end to the other are scaled up as SVG says. All exact; the arc's centre and
/// axes are irrational in general (docs/theory.md, "Curved outlines").
struct EllipticalArc {
  Rational rx;  ///< > 0
  Rational ry;  ///< > 0
  Rational rotation_degrees;
  bool large_arc = false;
  bool sweep = false;  ///< true: from the x axis towards the y axis (counter-clockwise, y up)
  friend bool operator==(const EllipticalArc&, const EllipticalArc&) = default;
};

/// One piece of a boundary, from its first control point to its last, all exact: a straight
/// segment (2 control points), a quadratic Bezier curve (3), a cubic one (4), or, with `arc`
/// set, an elliptical arc between its 2 control points.
struct CurveSegment {
  std::vector<Point2> control;
  std::optional<EllipticalArc> arc{};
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

/// Points whose convex hull holds the region, proven: every control point of its Bezier
/// curves and lines, and for each arc the corners of a few boxes around it.
std::vector<Point2> enclosing_points(const CurvedRegion& region);

/// Polygons on both sides of a curved region R: `inner` lies in R, R lies in `outer`, and every
/// point of either is within the tolerance of R's boundary or on the same side of it as in R
/// (docs/theory.md, "Curved outlines"). Each polygon's outer ring is counter-clockwise and its
/// holes clockwise.
struct RegionBounds {
  PolygonWithHoles inner;
  PolygonWithHoles outer;
  std::size_t pieces = 0;  ///< curve pieces after subdivision (lines counted once)
  /// Per curve, whether its chord ring runs counter-clockwise; for a region of one curve, the
  /// curve's own direction (docs/theory.md, "Curved outlines": fill rules).
  std::vector<bool> counter_clockwise;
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

/// Whether SVG's nonzero fill rule fills the same points as even-odd (the rule regions use):
/// true when every curve runs the other way from the curve it lies directly in. Empty when the
/// curves' polygons at the tolerances tried cannot tell.
std::optional<bool> nonzero_fill_is_even_odd(const CurvedRegion& region);

/// The point of a Bezier segment (or line, not an arc) at parameter t in [0, 1], exactly.
Point2 point_at(const CurveSegment& segment, const Rational& t);

}  // namespace cagecheck
