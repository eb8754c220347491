# Piece 2 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 10,
# among 5 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 2 in 5 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [30, 0], [30, -10], [50, 0], [80, 0], [110, -10], [120, 40], [110, 80], [70, 70], [0, 70]]
  reference: [60, 35]
robots:
  - {center: [132, 58], radius: 12}
  - {center: [60, 86], radius: 12}
  - {center: [-15, 59], radius: 12}
  - {center: [19, -21], radius: 12}
  - {center: [101, -22], radius: 12}
