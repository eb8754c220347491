// Points whose convex hull holds a curved region (its control points; boxes around its arcs),
// apart from the polygon code so that the scene reader needs no CGAL for its range checks.
#include <cagecheck/geometry/curved_region.hpp>

#include "geometry/elliptical_arc.hpp"

namespace cagecheck {

std::vector<Point2> enclosing_points(const CurvedRegion& region) {
  std::vector<Point2> out;
  for (const ClosedCurve& c : region.curves) {
    for (const CurveSegment& s : c.segments) {
      const std::vector<Point2> points =
          s.arc ? detail::arc_enclosure(s.control.front(), s.control.back(), *s.arc) : s.control;
      out.insert(out.end(), points.begin(), points.end());
    }
  }
  return out;
}

}  // namespace cagecheck
