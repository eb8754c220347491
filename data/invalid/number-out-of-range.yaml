# expect: number-out-of-range.yaml:5:15: robots[0].center[0]: the number 1e+103 is outside the supported range
object:
  vertices: [[0, 0], [1, 0], [0, 1]]
robots:
  - {center: [1e103, 0], radius: 1}
