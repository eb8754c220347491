# Piece 3 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 3 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 3 in 3 robots
expected_verdict: escapes
object:
  vertices: [[0, 0], [8, -172], [309, -166], [484, -165], [616, -167], [718, -172], [876, -194], [1031, -248], [1351.454902, -111.096798], [1209, -57], [1048.970624, -6.821297], [909, 16], [785, 26], [668, 29], [511, 26], [213, 14]]
  reference: [642, -87]
robots:
  - {center: [1046, 146], radius: 135}
  - {center: [197, 170], radius: 135}
  - {center: [642, -348], radius: 135}
