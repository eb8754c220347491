# The curved disc of disc-in-six-robots.yaml among six small robots on a wider ring: the gaps
# (2.1) are wider than the disc (2), so it escapes, proven on its outer polygons, which lie
# around the curves.
version: 1
name: curved disc in a wide ring
expected_verdict: escapes
object:
  path: "M 1 0 C 1 0.5523 0.5523 1 0 1 C -0.5523 1 -1 0.5523 -1 0 C -1 -0.5523 -0.5523 -1 0 -1 C 0.5523 -1 1 -0.5523 1 0 Z"
  reference: [0, 0]
robots:
  - {center: [2.7, 0], radius: 0.3}
  - {center: [1.35, 2.3383], radius: 0.3}
  - {center: [-1.35, 2.3383], radius: 0.3}
  - {center: [-2.7, 0], radius: 0.3}
  - {center: [-1.35, -2.3383], radius: 0.3}
  - {center: [1.35, -2.3383], radius: 0.3}
