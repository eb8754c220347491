#include "slice/cobstacle.hpp"

namespace cagecheck::detail {
namespace {

std::vector<BoundarySegment> union_of_pieces(const std::vector<ConvexPiece>& pieces,
                                             const Deadline& deadline) {
  std::vector<BoundarySegment> segments;
  for (const ConvexPiece& p : pieces) append_piece_boundary(p, segments);
  if (pieces.size() == 1) return segments;  // one convex piece is its own boundary
  return CoverArrangement(segments, deadline).union_boundary();
}

}  // namespace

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

std::vector<BoundarySegment> robot_shape_boundary(const std::vector<ConvexPiece>& reflected_body,
                                                  const Ring& disc, const Deadline& deadline) {
  const ConvexPiece disc_piece = to_kernel(disc);
  std::vector<ConvexPiece> pieces;
  pieces.reserve(reflected_body.size());
  for (const ConvexPiece& t : reflected_body) pieces.push_back(convex_sum(t, disc_piece));
  return union_of_pieces(pieces, deadline);
}

std::vector<BoundarySegment> obstacle_shape_boundary(const std::vector<Ring>& obstacle_triangles,
                                                     const std::vector<ConvexPiece>& reflected_body,
                                                     const Deadline& deadline) {
  std::vector<ConvexPiece> pieces;
  for (const Ring& o : obstacle_triangles) {
    const ConvexPiece obstacle_piece = to_kernel(o);
    deadline.check();
    for (const ConvexPiece& t : reflected_body) pieces.push_back(convex_sum(obstacle_piece, t));
  }
  return union_of_pieces(pieces, deadline);
}

}  // namespace cagecheck::detail
