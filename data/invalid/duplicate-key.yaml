# expect: duplicate-key.yaml:4:1: robots: key 'robots' appears twice
object: {vertices: [[0, 0], [1, 0], [0, 1]]}
robots: []
robots: []
