// CGAL unit: exact convex hulls of footprints, and the arrangement of them.
#include "closure/hull_links.hpp"

#include "slice/window_clip.hpp"

#include <CGAL/convex_hull_2.h>

#include <iterator>
#include <set>
#include <utility>

namespace cagecheck::detail {
namespace {

// The C-obstacle boundaries of G: per robot, the hull of its corners in both slices, clipped to
// the window where both slices use the robot clipped (then the hull holds what either slice
// covers inside the window, and nothing outside it is covered in either), whole otherwise.
std::vector<BoundarySegment> hull_segments(const std::vector<RobotFootprint>& a,
                                           const std::vector<RobotFootprint>& b,
                                           const std::optional<Window>& window) {
  std::vector<BoundarySegment> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::vector<KPoint> corners = a[i].corners;
    corners.insert(corners.end(), b[i].corners.begin(), b[i].corners.end());
    if (corners.size() < 3) continue;
    ConvexPiece hull;
    CGAL::convex_hull_2(corners.begin(), corners.end(), std::back_inserter(hull));
    if (hull.size() < 3) continue;  // no interior: covers nothing
    std::vector<BoundarySegment> piece;
    append_piece_boundary(hull, piece);
    const bool clip =
        window && (a[i].corners.empty() || a[i].clipped) && (b[i].corners.empty() || b[i].clipped);
    if (clip) {
      if (auto clipped = clipped_to_window(piece, *window)) piece = std::move(*clipped);
    }
    out.insert(out.end(), piece.begin(), piece.end());
  }
  return out;
}

}  // namespace

std::optional<std::vector<ArcLink>> hull_links(const ArcSlice& a, const ArcSlice& b,
                                               const Deadline& deadline) {
  if (!a.footprints || !b.footprints || a.footprints->size() != b.footprints->size())
    return std::nullopt;
  // One model, one window (ArcSlices sets it once); anything else is not this construction's.
  const std::optional<Window>& window = a.window;
  if (window.has_value() != b.window.has_value() ||
      (window && (window->lo != b.window->lo || window->hi != b.window->hi)))
    return std::nullopt;
  const CoverArrangement g(hull_segments(*a.footprints, *b.footprints, window), deadline);
  const LinkPoints points = g.link_points();
  std::vector<ArcLink> out;
  std::set<std::pair<std::size_t, std::size_t>> seen;
  const auto join = [&](const KPoint& p, bool must) {
    const auto ca = a.arrangement.component_at(p);
    const auto cb = b.arrangement.component_at(p);
    if (!ca || !cb) return !must;
    if (seen.insert({*ca, *cb}).second) out.push_back(ArcLink{*ca, *cb, p});
    return true;
  };
  for (const KPoint& p : points.components) {
    if (!join(p, true)) return std::nullopt;
  }
  for (const KPoint& p : points.isolated) join(p, false);
  return out;
}

}  // namespace cagecheck::detail
