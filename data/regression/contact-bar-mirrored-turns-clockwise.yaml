# Regression (symmetric objects): contact-bar-must-rotate.yaml mirrored (x to -x), so that the
# bar escapes by turning clockwise. The bar is symmetric under a half turn: the arcs cover [0, pi]
# only, and the escape's path goes from theta = 0 into the last arc, below 0, across the end of
# the period; its witness carries the last arcs' samples turned back by pi, and the independent
# validator checks it in the real scene.
version: 1
name: bar touching a robot, escapes by rotating first clockwise (mirrored)
expected_verdict: escapes
object:
  vertices: [[2, -0.2], [-2, -0.2], [-2, 0.2], [2, 0.2]]
robots:
  - {center: [1.0261, 2.8191], radius: 0.5}
  - {center: [1.9284, 2.2981], radius: 0.5}
  - {center: [2.5981, 1.5], radius: 0.5}
  - {center: [2.9544, 0.5209], radius: 0.5}
  - {center: [2.9544, -0.5209], radius: 0.5}
  - {center: [2.5981, -1.5], radius: 0.5}
  - {center: [1.9284, -2.2981], radius: 0.5}
  - {center: [1.0261, -2.8191], radius: 0.5}
  - {center: [0.0, -3.0], radius: 0.5}
  - {center: [-1.0261, -2.8191], radius: 0.5}
  - {center: [-1.9284, -2.2981], radius: 0.5}
  - {center: [-2.5981, -1.5], radius: 0.5}
  - {center: [-2.9544, -0.5209], radius: 0.5}
  - {center: [-2.9544, 0.5209], radius: 0.5}
  - {center: [-2.5981, 1.5], radius: 0.5}
  - {center: [-1.9284, 2.2981], radius: 0.5}
  - {center: [-1.0261, 2.8191], radius: 0.5}
  - {center: [-2.2, 0.35], radius: 0.25}
