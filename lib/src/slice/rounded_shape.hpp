// A robot's C-obstacle shape placed at an arc's sample with floating-point vertices (issue 7).
//
// Placing the exact shape (rotating and translating its rational vertices) gives every vertex
// twice as a lazy expression, and the sweep compares equal endpoints by evaluating both exactly:
// that was a third of a cage proof's profile. An arc's outer and inner sets only have to be a
// superset and a subset of F(theta) (docs/theory.md, "Over every orientation"), so the shape may
// move by a small amount `e` if its radius leaves room for it: a shape built for radius r - epsilon
// - margin and moved by at most e < margin cos(pi / k) stays inside the one for r - epsilon (an
// inscribed k-gon of radius s grown by d lies inside the one of radius s + d / cos(pi / k)), and
// one built for r + epsilon + margin, moved by at most e < margin, still holds the one for r +
// epsilon (a circumscribed polygon of radius s shrunk by d is the one of radius s - d). Both need
// the moved segments to keep the exact shape's topology: every segment pair without a common
// endpoint, and every endpoint and segment not incident to it, stays farther apart than 2 e, so
// moving each vertex straight to its new place never makes segments meet (the labels, and so
// the cover counts, stay valid). The vertices land on doubles, which the arrangement's interval
// filters compare without exact fallbacks.
#pragma once

#include "slice/cover_arrangement.hpp"

#include <cagecheck/geometry/rotation.hpp>

#include <optional>
#include <vector>

namespace cagecheck::detail {

class RoundedShape {
 public:
  /// From the exact boundary of a shape centred at the origin (vertices shared by exact value).
  /// `margin` is the largest vertex displacement placements may use (see placed()).
  RoundedShape(const std::vector<BoundarySegment>& exact, double margin);

  /// The shape rotated by `rotation` and translated by `center` with every vertex moved to a
  /// double at most `margin` / sqrt(2) from its exact place (each coordinate within margin / 2).
  /// nullopt when the shape's features are too close for that (placements would not be sound)
  /// or a vertex's enclosure is too wide; the caller then places it exactly.
  std::optional<std::vector<BoundarySegment>> placed(const ExactRotation& rotation,
                                                     const Point2& center) const;

  /// Whether every feature pair that must stay apart is certainly farther apart than twice the
  /// margin (if not, placed() always answers nullopt).
  bool movable() const { return movable_; }

 private:
  struct Edge {
    std::size_t source;
    std::size_t target;
    int left;
    int right;
  };
  std::vector<double> x_lo_, x_hi_, y_lo_, y_hi_;  // enclosures of the exact vertices
  std::vector<Edge> edges_;
  double margin_;
  bool movable_ = false;
};

}  // namespace cagecheck::detail
