# A lens drawn as two circular arcs of radius 1.2 through (0, -1) and (0, 1), with a round hole
# of radius 0.2 drawn as two half circles, among the six robots of disc-in-six-robots.yaml. The
# arcs' centres (+-sqrt(0.44), 0) are irrational and bounded exactly; the lens is 1.07 wide at
# its narrowest, wider than the 0.9 gaps between the robots. Caged, proven on the inner polygons.
version: 1
name: lens with a hole in six robots
expected_verdict: caged
object:
  path: "M 0 -1 A 1.2 1.2 0 0 1 0 1 A 1.2 1.2 0 0 1 0 -1 Z
         M 0.2 0 A 0.2 0.2 0 0 0 -0.2 0 A 0.2 0.2 0 0 0 0.2 0 Z"
  reference: [0, 0]
robots:
  - {center: [1.9, 0], radius: 0.5}
  - {center: [0.95, 1.6454], radius: 0.5}
  - {center: [-0.95, 1.6454], radius: 0.5}
  - {center: [-1.9, 0], radius: 0.5}
  - {center: [-0.95, -1.6454], radius: 0.5}
  - {center: [0.95, -1.6454], radius: 0.5}
