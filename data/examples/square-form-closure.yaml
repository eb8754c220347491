# A square of side 2 touched by six robots of radius 1/2: two on its right side, one on its left,
# one on top and two below, off the midpoints so that the contact normals do not meet in one
# point. No motion at all keeps every contact from pressing in, not even to first order (form
# closure): `verify` answers immobilized (exit code 4), a grasp rather than a cage.
name: square in form closure by six touching robots
expected_verdict: immobilized
object:
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
robots:
  - {center: [1.5, 0.5], radius: 0.5}
  - {center: [1.5, -0.5], radius: 0.5}
  - {center: [-1.5, 0.5], radius: 0.5}
  - {center: [-0.5, 1.5], radius: 0.5}
  - {center: [-0.5, -1.5], radius: 0.5}
  - {center: [0.5, -1.5], radius: 0.5}
