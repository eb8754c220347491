// The perturbations `margin` tries for its upper bound (docs/theory.md, "The upper bound"):
// which robots move which way. Doubles choose the directions; every candidate is then verified,
// so nothing here decides a verdict.
#pragma once

#include <cagecheck/scene/scene.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace cagecheck::detail {

/// A perturbation's shape: each robot's centre moves by delta times its direction (length at most
/// 1, exactly).
using Directions = std::vector<Point2>;

/// The scene with each robot's centre moved by `delta` times its direction.
Scene moved(const Scene& scene, const Directions& d, const Rational& delta);

/// Robot i alone moved: straight away from the reference point, then in eight directions.
void append_single_moves(std::vector<Directions>& out, const Scene& scene, std::size_t i);

/// The candidates, the likeliest first: neighbours moved apart (widest gap first), every robot
/// moved straight away from the reference point, the robots split in two by a line through the
/// reference point (the two widest gaps; every gap when not `first_round`), then, when not
/// `first_round`, each robot alone. The first round is a few candidates: near the critical
/// margin each verify is slow, and trying every robot alone at every size first cost a ring of
/// six 90 verifies.
std::vector<Directions> candidate_perturbations(const Scene& scene, bool first_round);

/// The moves that clear the way of the shrunk cage's escape (`witness`, found in `scene` with
/// its radii reduced): each robot the escape would cut into at full radius moves straight away
/// from where the object passes it closest, in proportion to how deep (the deepest by delta), so
/// that near delta = the shrink the same escape passes the full-sized robots wherever it passed
/// each robot on one side. Empty when the escape cuts into no robot.
std::optional<Directions> clearing_moves(const Scene& scene, const EscapeWitness& witness);

/// The moves after which the shrunk cage's escape (`witness`, found in `scene` with its radii
/// reduced) passes every robot at full radius with `target` to spare (tightest_pose.hpp's
/// clearing_offsets), as directions and their size: each robot moves by delta times its
/// direction, the farthest by delta. Empty when some robot cannot be pushed clear, or none needs
/// to be. The same escape, followed again, then lets the object out of the moved scene: a
/// perturbation about as large as the shrink, the nearest the upper bound can come to the lower.
std::optional<std::pair<Directions, Rational>> moves_off_escape(const Scene& scene,
                                                                const EscapeWitness& witness,
                                                                double target);

/// Every robot can move straight from its place to its place moved by `delta` without passing
/// through the object where the file puts it (exact: no point of the swept disc inside the
/// object). A robot held in the object's hole cannot jump across the object's body to let it go.
bool moves_clear_of_object(const Scene& scene, const Directions& d, const Rational& delta);

}  // namespace cagecheck::detail
