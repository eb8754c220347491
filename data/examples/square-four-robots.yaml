# A square of side 2 inside a ring of four robots of radius 1/2. At theta = 0 its slice is
# bounded (the reference point stays in [-0.7, 0.7]^2); turned by 30 degrees it is not.
name: square in a ring of four robots
expected_verdict: escapes
object:
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
robots:
  - {center: [2.2, 0], radius: 0.5}
  - {center: [0, 2.2], radius: 0.5}
  - {center: [-2.2, 0], radius: 0.5}
  - {center: [0, -2.2], radius: 0.5}
