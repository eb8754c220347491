# expect: radius-not-positive.yaml:5:30: robots[0].radius: the radius must be positive, found -1/4
object:
  vertices: [[0, 0], [1, 0], [0, 1]]
robots:
  - {center: [3, 0], radius: -0.25}
