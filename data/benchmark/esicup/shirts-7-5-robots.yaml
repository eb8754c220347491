# Piece 7 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 100,
# among 5 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 7 in 5 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [800, 0], [800, 200], [600, 200], [400, 100], [300, 100], [200, 200], [-100, 200]]
  reference: [374, 92]
robots:
  - {center: [892, 260], radius: 90}
  - {center: [374, 220], radius: 90}
  - {center: [-172, 270], radius: 90}
  - {center: [228, -109], radius: 90}
  - {center: [520, -109], radius: 90}
