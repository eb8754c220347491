# expect: yaml-syntax.yaml:4:1: not valid YAML or JSON: end of sequence flow not found
object:
  vertices: [[0, 0], [1, 0]
robots: []
