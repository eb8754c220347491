#include "slice/cobstacle.hpp"

#include <algorithm>
#include <utility>

namespace cagecheck::detail {

namespace {

// Regions at most this many are united in one arrangement; more are split in two halves, each
// united first (measured on glyph outlines of 130-270 pieces: 8 is within the noise of 4 and 16,
// and a quarter faster than one arrangement of them all).
constexpr std::size_t kRegionsAtOnce = 8;

// A region with where it lies along the axis the next split cuts (its boundary's mean, in
// doubles: it decides only how the regions are grouped, never what their union is).
struct PlacedRegion {
  double along = 0;
  const std::vector<BoundarySegment>* boundary = nullptr;
};

// The union of open regions as the union of the unions of two halves: the union of open sets is
// associative, and the boundary a union leaves (slits included) is itself a region's labelled
// boundary, so a second arrangement unites two of them exactly (docs/theory.md, "Minkowski sums
// that keep their holes"). Halves cut across alternate axes keep each half's regions together, so
// that most of their overlaps are resolved in small arrangements and only the two outlines meet
// in the large one.
std::vector<BoundarySegment> united(std::vector<PlacedRegion> regions, bool along_x,
                                    const Deadline& deadline) {
  if (regions.size() <= kRegionsAtOnce) {
    if (regions.size() == 1) return *regions.front().boundary;  // its own union
    std::vector<BoundarySegment> segments;
    for (const PlacedRegion& r : regions)
      segments.insert(segments.end(), r.boundary->begin(), r.boundary->end());
    return CoverArrangement(segments, deadline).union_boundary();
  }
  for (PlacedRegion& r : regions) {
    double sum = 0;
    for (const BoundarySegment& s : *r.boundary)
      sum += CGAL::to_double(along_x ? s.source.x() : s.source.y());
    r.along = sum / static_cast<double>(std::max<std::size_t>(1, r.boundary->size()));
  }
  std::stable_sort(regions.begin(), regions.end(),
                   [](const PlacedRegion& a, const PlacedRegion& b) { return a.along < b.along; });
  const auto middle = regions.begin() + static_cast<std::ptrdiff_t>(regions.size() / 2);
  std::vector<BoundarySegment> both =
      united(std::vector<PlacedRegion>(regions.begin(), middle), !along_x, deadline);
  const std::vector<BoundarySegment> second =
      united(std::vector<PlacedRegion>(middle, regions.end()), !along_x, deadline);
  both.insert(both.end(), second.begin(), second.end());
  return CoverArrangement(both, deadline).union_boundary();
}

}  // namespace

std::vector<BoundarySegment> union_of_regions(
    const std::vector<std::vector<BoundarySegment>>& regions, const Deadline& deadline) {
  std::vector<PlacedRegion> placed;
  placed.reserve(regions.size());
  for (const auto& r : regions) {
    if (!r.empty()) placed.push_back(PlacedRegion{0, &r});
  }
  if (placed.empty()) return {};
  return united(std::move(placed), true, deadline);
}

std::vector<BoundarySegment> union_of_pieces(const std::vector<ConvexPiece>& pieces,
                                             const Deadline& deadline) {
  std::vector<std::vector<BoundarySegment>> regions(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) append_piece_boundary(pieces[i], regions[i]);
  return union_of_regions(regions, deadline);
}

std::vector<ConvexPiece> reflected_rotated(const std::vector<Ring>& body_triangles,
                                           const ExactRotation& rotation) {
  std::vector<ConvexPiece> out;
  out.reserve(body_triangles.size());
  for (const Ring& t : body_triangles) {
    ConvexPiece piece;
    for (const Point2& v : t) {
      const Point2 r = rotation.apply(v);
      piece.push_back(KPoint(to_ft(-r.x), to_ft(-r.y)));
    }
    out.push_back(std::move(piece));
  }
  return out;
}

void append_obstacle_sums(const std::vector<Ring>& obstacle_triangles,
                          const std::vector<ConvexPiece>& reflected_body,
                          std::vector<ConvexPiece>& out, const Deadline& deadline) {
  for (const Ring& o : obstacle_triangles) {
    const ConvexPiece obstacle_piece = to_kernel(o);
    deadline.check();
    for (const ConvexPiece& t : reflected_body) out.push_back(convex_sum(obstacle_piece, t));
  }
}

std::vector<BoundarySegment> obstacle_shape_boundary(const std::vector<Ring>& obstacle_triangles,
                                                     const std::vector<ConvexPiece>& reflected_body,
                                                     const Deadline& deadline) {
  std::vector<ConvexPiece> pieces;
  append_obstacle_sums(obstacle_triangles, reflected_body, pieces, deadline);
  return union_of_pieces(pieces, deadline);
}

}  // namespace cagecheck::detail
