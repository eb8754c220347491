# Piece 3 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 100,
# among 8 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 3 in 8 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [400, 0], [400, 200], [300, 300], [0, 300]]
  reference: [193, 145]
robots:
  - {center: [452, 197], radius: 40}
  - {center: [326, 344], radius: 40}
  - {center: [152, 352], radius: 40}
  - {center: [-44, 304], radius: 40}
  - {center: [-52, 96], radius: 40}
  - {center: [66, -44], radius: 40}
  - {center: [232, -52], radius: 40}
  - {center: [444, -23], radius: 40}
