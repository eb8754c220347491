# Piece 7 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 100,
# among 8 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 7 in 8 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [800, 0], [800, 200], [600, 200], [400, 100], [300, 100], [200, 200], [-100, 200]]
  reference: [374, 92]
robots:
  - {center: [918, 200], radius: 90}
  - {center: [488, 262], radius: 90}
  - {center: [349, 218], radius: 90}
  - {center: [63, 300], radius: 90}
  - {center: [-126, -7], radius: 90}
  - {center: [246, -100], radius: 90}
  - {center: [416, -118], radius: 90}
  - {center: [661, -100], radius: 90}
