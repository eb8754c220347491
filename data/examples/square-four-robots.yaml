# A unit square object (side 2) inside a ring of four robots: caged at every orientation.
name: square in a ring of four robots
object:
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
robots:
  - {center: [2.2, 0], radius: 0.5}
  - {center: [0, 2.2], radius: 0.5}
  - {center: [-2.2, 0], radius: 0.5}
  - {center: [0, -2.2], radius: 0.5}
