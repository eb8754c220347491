# Piece 3 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 8 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 3 in 8 robots
expected_verdict: escapes
object:
  vertices: [[0, 0], [8, -172], [309, -166], [484, -165], [616, -167], [718, -172], [876, -194], [1031, -248], [1351.454902, -111.096798], [1209, -57], [1048.970624, -6.821297], [909, 16], [785, 26], [668, 29], [511, 26], [213, 14]]
  reference: [642, -87]
robots:
  - {center: [1356, 55], radius: 135}
  - {center: [819, 177], radius: 135}
  - {center: [584, 205], radius: 135}
  - {center: [250, 175], radius: 135}
  - {center: [-138, -242], radius: 135}
  - {center: [489, -316], radius: 135}
  - {center: [693, -346], radius: 135}
  - {center: [1101, -394], radius: 135}
