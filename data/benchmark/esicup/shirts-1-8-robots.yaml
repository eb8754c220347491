# Piece 1 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 10,
# among 8 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 1 in 8 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [110, 0], [120, 20], [110, 30], [110, 50], [100, 60], [60, 50], [30, 60], [0, 50], [-10, 30]]
  reference: [54, 27]
robots:
  - {center: [127, 42], radius: 13}
  - {center: [83, 71], radius: 13}
  - {center: [45, 71], radius: 13}
  - {center: [-3, 65], radius: 13}
  - {center: [-22, 12], radius: 13}
  - {center: [25, -16], radius: 13}
  - {center: [63, -17], radius: 13}
  - {center: [116, -14], radius: 13}
