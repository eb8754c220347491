# Regression (issue 36, item 14): the plate is symmetric under a half turn, and the robot sits in
# one of its two holes. The plate swings about the robot until its long arm meets the peg beside
# the robot, at about 160 degrees either way, so every orientation of the half turn's arcs is
# reached (the two swings meet beyond 90 degrees) — but at 180 degrees the robot would have to be in
# the other hole. verify used to say "the object can turn a full circle"; the orientations the
# plate itself reaches are short of a turn, and the report says both.
version: 1
name: two-hole plate swinging about a robot in one hole, blocked by a peg
expected_verdict: caged
object:
  vertices: [[-3, "-1/2"], [3, "-1/2"], [3, "1/2"], [-3, "1/2"]]
  holes:
    - [["17/10", "-3/10"], ["17/10", "3/10"], ["23/10", "3/10"], ["23/10", "-3/10"]]
    - [["-23/10", "-3/10"], ["-23/10", "3/10"], ["-17/10", "3/10"], ["-17/10", "-3/10"]]
  reference: [0, 0]
robots:
  - {center: [2, 0], radius: "1/5"}
obstacles:
  - vertices: [["69/20", "-1/20"], ["71/20", "-1/20"], ["71/20", "1/20"], ["69/20", "1/20"]]
