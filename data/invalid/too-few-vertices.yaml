# expect: too-few-vertices.yaml:3:13: object.vertices: a polygon needs at least 3 distinct vertices, found 2
object:
  vertices: [[0, 0], [1, 0], [1, 0], [0, 0]]
robots: []
