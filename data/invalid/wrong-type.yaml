# expect: wrong-type.yaml:3:13: object.vertices: expected a list of vertices [[x, y], ...], found '5'
object:
  vertices: 5
robots: []
