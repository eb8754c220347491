# A robot of radius 1/2 in the 2x2 square hole of a 6x6 plate reaches (1 - 1/2) sqrt 2 = 0.70711
# at every orientation (the hole turns about its own centre, the reference point). With the
# threshold at 1.0001 times that reach the truth is `caged`. Before the plate around the hole became
# one covered set of the outer model (docs/theory.md, "A robot in a hole"), the cores of the
# plate's convex pieces lost to first order at the hole's corners: the cage at 1.0001 needed 8192
# arcs (20 s) and was `undecided` at the old limit of 4096; now 64 arcs.
version: 1
name: robot in a hole, threshold 1.0001 times its reach
expected_verdict: caged
object:
  vertices: [[-3, -3], [3, -3], [3, 3], [-3, 3]]
  holes:
    - [[-1, -1], [-1, 1], [1, 1], [1, -1]]
  reference: [0, 0]
robots:
  - {center: [0, 0], radius: "1/2"}
threshold: 0.70717749
