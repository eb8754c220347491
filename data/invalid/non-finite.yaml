# expect: non-finite.yaml:5:15: robots[0].center[0]: '.inf' is not a finite number
object:
  vertices: [[0, 0], [1, 0], [0, 1]]
robots:
  - {center: [.inf, 0], radius: 1}
