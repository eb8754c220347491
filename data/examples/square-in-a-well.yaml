# A unit square resting in a U of walls two high (docs/cli.md, energy): under gravity (0, -1) it
# needs its centre of mass lifted by exactly 2 to get out, over a wall's top face lying flat on it.
name: square in a well
expected_verdict: escapes
object:
  vertices: [[-0.5, 0], [0.5, 0], [0.5, 1], [-0.5, 1]]
robots: []
obstacles:
  - vertices: [[-3, -1], [3, -1], [3, 0], [-3, 0]]
  - vertices: [[-3, 0], [-2, 0], [-2, 2], [-3, 2]]
  - vertices: [[2, 0], [3, 0], [3, 2], [2, 2]]
