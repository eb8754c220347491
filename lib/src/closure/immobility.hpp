// First-order immobility (form closure) of the object by touching robots: a proof that the
// free configurations around the pose are the pose alone (docs/theory.md, "What the answers mean",
// `immobilized`).
#pragma once

#include <cagecheck/scene/scene.hpp>

namespace cagecheck::detail {

/// True when the robots that touch the object (distance exactly r, exact) immobilize it to first
/// order: with frictionless point contacts at x_i and normals n_i (towards the robot), no twist
/// (v, w) other than zero keeps every contact from pressing in, n_i . (v + w J(x_i - p0)) <= 0.
/// That holds iff the rows (n_i, J(x_i - p0) . n_i) positively span R^3, i.e. the origin lies in
/// the interior of their convex hull, decided exactly over all supporting planes through three
/// rows. First-order immobility implies immobility. False when an obstacle touches the object
/// (its contacts are not analysed) or when the test is inconclusive (second-order cases).
bool first_order_immobilized(const Scene& scene);

}  // namespace cagecheck::detail
