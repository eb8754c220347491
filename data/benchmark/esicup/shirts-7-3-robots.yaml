# Piece 7 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 100,
# among 3 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 7 in 3 robots
expected_verdict: escapes
object:
  vertices: [[0, 0], [800, 0], [800, 200], [600, 200], [400, 100], [300, 100], [200, 200], [-100, 200]]
  reference: [374, 92]
robots:
  - {center: [739, 302], radius: 90}
  - {center: [5, 305], radius: 90}
  - {center: [374, -120], radius: 90}
