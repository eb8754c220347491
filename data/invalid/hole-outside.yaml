# expect: hole-outside.yaml:5:7: object.holes[0]: the hole lies outside the object's outer boundary
object:
  vertices: [[0, 0], [4, 0], [4, 4], [0, 4]]
  holes:
    - [[5, 5], [6, 5], [6, 6]]
robots: []
