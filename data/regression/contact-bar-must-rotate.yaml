# Regression (issue 18, contact at the start): data/examples/bar-must-rotate-to-escape.yaml with
# one more robot, of radius 1/4, touching the bar's corner (2, 0.2) along the direction (4/5, 3/5).
# The bar escapes by turning upright and sliding out through the gap at the top, but a turn at
# its pose needs clearance it does not have, and the inner start slice (robots as circumscribed
# polygons) covers the start: verify answered `undecided` ("the object touches a robot ... no
# escape can be proven") at 4096 arcs. Now its witness first translates away from the contact.
version: 1
name: bar touching a robot, escapes by rotating first
expected_verdict: escapes
object:
  vertices: [[-2, -0.2], [2, -0.2], [2, 0.2], [-2, 0.2]]
robots:
  - {center: [-1.0261, 2.8191], radius: 0.5}
  - {center: [-1.9284, 2.2981], radius: 0.5}
  - {center: [-2.5981, 1.5], radius: 0.5}
  - {center: [-2.9544, 0.5209], radius: 0.5}
  - {center: [-2.9544, -0.5209], radius: 0.5}
  - {center: [-2.5981, -1.5], radius: 0.5}
  - {center: [-1.9284, -2.2981], radius: 0.5}
  - {center: [-1.0261, -2.8191], radius: 0.5}
  - {center: [-0.0, -3.0], radius: 0.5}
  - {center: [1.0261, -2.8191], radius: 0.5}
  - {center: [1.9284, -2.2981], radius: 0.5}
  - {center: [2.5981, -1.5], radius: 0.5}
  - {center: [2.9544, -0.5209], radius: 0.5}
  - {center: [2.9544, 0.5209], radius: 0.5}
  - {center: [2.5981, 1.5], radius: 0.5}
  - {center: [1.9284, 2.2981], radius: 0.5}
  - {center: [1.0261, 2.8191], radius: 0.5}
  - {center: [2.2, 0.35], radius: 0.25}
