# A disc drawn as SVG path data (four cubic Bezier curves, the usual approximation of a circle of
# radius 1) in a ring of six robots whose gaps (0.9) are narrower than it: caged, proven on the
# disc's inner polygons (docs/theory.md, "Curved outlines").
version: 1
name: curved disc in six robots
expected_verdict: caged
object:
  path: "M 1 0 C 1 0.5523 0.5523 1 0 1 C -0.5523 1 -1 0.5523 -1 0 C -1 -0.5523 -0.5523 -1 0 -1 C 0.5523 -1 1 -0.5523 1 0 Z"
  reference: [0, 0]
robots:
  - {center: [1.9, 0], radius: 0.5}
  - {center: [0.95, 1.6454], radius: 0.5}
  - {center: [-0.95, 1.6454], radius: 0.5}
  - {center: [-1.9, 0], radius: 0.5}
  - {center: [-0.95, -1.6454], radius: 0.5}
  - {center: [0.95, -1.6454], radius: 0.5}
