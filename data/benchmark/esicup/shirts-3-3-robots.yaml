# Piece 3 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 100,
# among 3 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 3 in 3 robots
expected_verdict: escapes
object:
  vertices: [[0, 0], [400, 0], [400, 200], [300, 300], [0, 300]]
  reference: [193, 145]
robots:
  - {center: [405, 268], radius: 40}
  - {center: [-46, 283], radius: 40}
  - {center: [193, -53], radius: 40}
