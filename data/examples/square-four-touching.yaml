# A square of side 2 with four robots of radius 1 touching the midpoints of its sides. It cannot
# translate, and turning brings a side closer to a robot's centre: it is held, but only to second
# order (all contact normals pass through its centre). cagecheck proves immobility to first order
# only, so it answers caged, noting that the object cannot translate at its pose.
name: square held by four robots at its side midpoints
expected_verdict: caged
object:
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
robots:
  - {center: [2, 0], radius: 1}
  - {center: [0, 2], radius: 1}
  - {center: [-2, 0], radius: 1}
  - {center: [0, -2], radius: 1}
