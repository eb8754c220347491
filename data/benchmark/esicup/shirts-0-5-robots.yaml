# Piece 0 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 100,
# among 5 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 0 in 5 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [700, 100], [700, 500], [0, 700], [-100, 500], [-100, 400], [-200, 300], [-100, 200]]
  reference: [267, 329]
robots:
  - {center: [814, 507], radius: 90}
  - {center: [267, 744], radius: 90}
  - {center: [-214, 485], radius: 90}
  - {center: [-39, -93], radius: 90}
  - {center: [529, -32], radius: 90}
