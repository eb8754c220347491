# A bar (4 x 0.4) inside a ring of seventeen robots (radius 1/2, ring radius 3) with one gap,
# about 1.05 wide, at the top. Lying flat (theta = 0) it cannot leave: its slice is bounded. It
# escapes only by first turning upright, then sliding out through the gap.
name: long bar that escapes only by rotating first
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
