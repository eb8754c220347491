# Regression (issue 18): peg-in-square-hole.yaml with a peg of half-size 0.6 (circumradius 0.85,
# clearance 0.15 while the plate turns about the hole's centre), so that the escape is decided
# within the default limits. Half a turn moves the reference point (1/2, 0) by 1, beyond the
# threshold 9/10. An outer model that erodes the peg into a larger, reflected square calls it
# caged at coarse arcs.
version: 1
name: peg-in-square-hole-decidable
expected_verdict: escapes
object:
  vertices: [[-10, -10], [10, -10], [10, 10], [-10, 10]]
  holes:
    - [[-1, -1], [-1, 1], [1, 1], [1, -1]]
  reference: ["1/2", 0]
robots: []
obstacles:
  - vertices: [["-6/10", "-6/10"], ["6/10", "-6/10"], ["6/10", "6/10"], ["-6/10", "6/10"]]
threshold: "9/10"
