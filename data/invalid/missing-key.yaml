# expect: missing-key.yaml:2:1: missing required key 'robots' (write 'robots: []' for a scene with obstacles o
object:
  vertices: [[0, 0], [1, 0], [0, 1]]
