# Piece 0 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 100,
# among 3 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 0 in 3 robots
expected_verdict: escapes
object:
  vertices: [[0, 0], [700, 100], [700, 500], [0, 700], [-100, 500], [-100, 400], [-200, 300], [-100, 200]]
  reference: [267, 329]
robots:
  - {center: [738, 601], radius: 90}
  - {center: [-188, 592], radius: 90}
  - {center: [267, -82], radius: 90}
