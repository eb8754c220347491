# expect: self-intersection.yaml:6:7: object.vertices[2]: the polygon intersects itself: its edge from vertex
object:
  vertices:
    - [0, 0]
    - [2, 2]
    - [2, 0]
    - [0, 2]
robots: []
