# Regression (issue 18): verify said `caged` (displacement at most 0.424, +-11 degrees) for this
# escape. A 20x20 plate with a 2x2 hole sits around a fixed square peg of half-size 0.7, whose
# circumradius (0.99) is under the hole's half-width 1: the plate spins about the peg, and half a
# turn about the hole's centre moves the reference point (1/2, 0) by 1, beyond the threshold 9/10.
# The eroded peg (see keyhole-plate.yaml) blocked the turn. The truth is `escapes`, but the turn
# keeps a clearance of only 0.01 while the plate's radius is 14.5: the inner model needs arcs
# narrower than about 0.04 degrees over the whole half turn, and the refinement (which splits the
# arcs near the escaping orientations) stops at its arc limit first: the proof alone answers
# `undecided` (VerifyOptions::sampled_escapes off). The sampling planner finds the turn about the
# peg, and its path is validated exactly (issue 38, item 6), so verify answers `escapes`; what
# must never come back is `caged`.
version: 1
name: peg-in-square-hole
expected_verdict: escapes
object:
  vertices: [[-10, -10], [10, -10], [10, 10], [-10, 10]]
  holes:
    - [[-1, -1], [-1, 1], [1, 1], [1, -1]]
  reference: ["1/2", 0]
robots: []
obstacles:
  - vertices: [["-7/10", "-7/10"], ["7/10", "-7/10"], ["7/10", "7/10"], ["-7/10", "7/10"]]
threshold: "9/10"
