# expect: holes-overlap.yaml:6:7: object.holes[1]: the hole overlaps or touches object.holes[0]
object:
  vertices: [[0, 0], [9, 0], [9, 9], [0, 9]]
  holes:
    - [[1, 1], [5, 1], [5, 5], [1, 5]]
    - [[4, 4], [6, 4], [6, 6], [4, 6]]
robots: []
