# Piece 1 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 10,
# among 3 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 1 in 3 robots
expected_verdict: escapes
object:
  vertices: [[0, 0], [110, 0], [120, 20], [110, 30], [110, 50], [100, 60], [60, 50], [30, 60], [0, 50], [-10, 30]]
  reference: [54, 27]
robots:
  - {center: [119, 65], radius: 13}
  - {center: [-8, 63], radius: 13}
  - {center: [54, -17], radius: 13}
