# Piece 2 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 10,
# among 8 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 2 in 8 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [30, 0], [30, -10], [50, 0], [80, 0], [110, -10], [120, 40], [110, 80], [70, 70], [0, 70]]
  reference: [60, 35]
robots:
  - {center: [134, 50], radius: 12}
  - {center: [97, 91], radius: 12}
  - {center: [50, 86], radius: 12}
  - {center: [-9, 81], radius: 12}
  - {center: [-16, 20], radius: 12}
  - {center: [21, -23], radius: 12}
  - {center: [70, -16], radius: 12}
  - {center: [125, -9], radius: 12}
