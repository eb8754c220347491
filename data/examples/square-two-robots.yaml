# The same square with only two robots: it slides away between them.
name: square between two robots
expected_verdict: escapes
object:
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
robots:
  - {center: [2.2, 0], radius: 0.5}
  - {center: [-2.2, 0], radius: 0.5}
