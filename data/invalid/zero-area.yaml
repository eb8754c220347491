# expect: zero-area.yaml:3:13: object.vertices: the polygon has zero area (all vertices on one line)
object:
  vertices: [[0, 0], [1, 1], [3, 3]]
robots: []
