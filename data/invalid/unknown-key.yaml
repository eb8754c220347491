# expect: unknown-key.yaml:5:1: obstacels: unknown key 'obstacels' (did you mean 'obstacles'?); allowed here:
object:
  vertices: [[0, 0], [1, 0], [0, 1]]
robots: []
obstacels: []
