# Piece 3 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 5 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 3 in 5 robots
expected_verdict: escapes
object:
  vertices: [[0, 0], [8, -172], [309, -166], [484, -165], [616, -167], [718, -172], [876, -194], [1031, -248], [1351.454902, -111.096798], [1209, -57], [1048.970624, -6.821297], [909, 16], [785, 26], [668, 29], [511, 26], [213, 14]]
  reference: [642, -87]
robots:
  - {center: [1221, 101], radius: 135}
  - {center: [642, 209], radius: 135}
  - {center: [-67, 143], radius: 135}
  - {center: [465, -330], radius: 135}
  - {center: [836, -353], radius: 135}
