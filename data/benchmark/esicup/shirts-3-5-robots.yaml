# Piece 3 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 100,
# among 5 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 3 in 5 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [400, 0], [400, 200], [300, 300], [0, 300]]
  reference: [193, 145]
robots:
  - {center: [441, 226], radius: 40}
  - {center: [193, 353], radius: 40}
  - {center: [-51, 224], radius: 40}
  - {center: [52, -49], radius: 40}
  - {center: [334, -49], radius: 40}
