# Piece 0 of the ESICUP data set SHIRTS (garment pieces; see
# data/benchmark/README.md for the source and licence), its units times 100,
# among 8 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: shirts piece 0 in 8 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [700, 100], [700, 500], [0, 700], [-100, 500], [-100, 400], [-200, 300], [-100, 200]]
  reference: [267, 329]
robots:
  - {center: [818, 439], radius: 90}
  - {center: [499, 676], radius: 90}
  - {center: [181, 759], radius: 90}
  - {center: [-172, 622], radius: 90}
  - {center: [-264, 223], radius: 90}
  - {center: [-23, -105], radius: 90}
  - {center: [347, -72], radius: 90}
  - {center: [750, 6], radius: 90}
