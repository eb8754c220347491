# The lens of lens-in-six-robots.yaml among six small robots on a wider ring: the gaps (2.1) are
# wider than the lens, so it escapes, proven on its outer polygons, which lie around the arcs.
version: 1
name: lens in a wide ring
expected_verdict: escapes
object:
  path: "M 0 -1 A 1.2 1.2 0 0 1 0 1 A 1.2 1.2 0 0 1 0 -1 Z
         M 0.2 0 A 0.2 0.2 0 0 0 -0.2 0 A 0.2 0.2 0 0 0 0.2 0 Z"
  reference: [0, 0]
robots:
  - {center: [2.7, 0], radius: 0.3}
  - {center: [1.35, 2.3383], radius: 0.3}
  - {center: [-1.35, 2.3383], radius: 0.3}
  - {center: [-2.7, 0], radius: 0.3}
  - {center: [-1.35, -2.3383], radius: 0.3}
  - {center: [1.35, -2.3383], radius: 0.3}
