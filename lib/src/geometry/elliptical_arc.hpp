// An elliptical arc cut into pieces that each lie, proven, in the convex hull of a few rational
// points near it (docs/theory.md, "Curved outlines", "Arcs"). The arc's centre and axes are
// irrational in general: they are held in rational intervals, the pieces' polygon vertices are
// rational points within a grid cell of the true ones, and each hull holds the true piece.
#pragma once

#include <cagecheck/geometry/curved_region.hpp>

#include <string>
#include <variant>
#include <vector>

namespace cagecheck::detail {

/// A piece of a flattened boundary: the polygon vertex it starts at, and points whose convex
/// hull holds the piece, that vertex and the next piece's (none for a straight piece).
struct FlatPiece {
  Point2 start;
  std::vector<Point2> hull;
};

/// Why an arc could not be cut: more pieces than `room`, or the arithmetic could not decide its
/// shape at any precision tried (an arc within 2^-4000 of another shape).
struct ArcPiecesProblem {
  bool too_many = false;
  std::string message;
};

/// The pieces of the arc from `from` to `to` (different points), in order, each hull within
/// `limit` of the segment from its piece's start to the next one's (the last ends at `to`).
std::variant<std::vector<FlatPiece>, ArcPiecesProblem> arc_pieces(const Point2& from,
                                                                  const Point2& to,
                                                                  const EllipticalArc& arc,
                                                                  const Rational& limit,
                                                                  std::size_t room);

/// Points whose convex hull holds the arc.
std::vector<Point2> arc_enclosure(const Point2& from, const Point2& to, const EllipticalArc& arc);

}  // namespace cagecheck::detail
