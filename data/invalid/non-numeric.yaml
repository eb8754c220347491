# expect: non-numeric.yaml:6:13: robots[0].radius: 'half' is not a number
object:
  vertices: [[0, 0], [1, 0], [0, 1]]
robots:
  - center: [3, 0]
    radius: half
