# Regression (issue 18): verify said `caged` (displacement at most 0.424, +-11 degrees) for this
# escape. A 20x20 plate with a 2x2 hole sits around a fixed square peg of half-size 0.7, whose
# circumradius (0.99) is under the hole's half-width 1: the plate spins about the peg, and half a
# turn about the hole's centre moves the reference point (1/2, 0) by 1, beyond the threshold 9/10.
# The eroded peg (see keyhole-plate.yaml) blocked the turn. The truth is `escapes`, but the turn
# keeps a clearance of only 0.01. The sampling planner finds the turn about the peg, and its path
# is validated exactly, so verify answers `escapes` in about a second. The proof alone
# (VerifyOptions::sampled_escapes off) was undecided at 16384 arcs: refinement split only the
# arcs whose reached components escape (turned by about 80 degrees), never the way there. Split
# wherever the outer graph reaches, the arc graph proves the escape at 512 arcs. What must never
# come back is `caged`.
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
