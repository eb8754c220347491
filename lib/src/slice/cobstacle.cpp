#include "slice/cobstacle.hpp"

namespace cagecheck::detail {

std::vector<BoundarySegment> union_of_pieces(const std::vector<ConvexPiece>& pieces,
                                             const Deadline& deadline) {
  std::vector<BoundarySegment> segments;
  for (const ConvexPiece& p : pieces) append_piece_boundary(p, segments);
  if (pieces.size() <= 1) return segments;  // one convex piece is its own boundary
  return CoverArrangement(segments, deadline).union_boundary();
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
