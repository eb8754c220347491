# Piece 6 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 3 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 6 in 3 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [-4, -123], [-8, -291], [-17, -454], [-40, -620], [119, -619], [246, -538], [352, -501], [492, -458], [647, -416], [766, -369], [913, -302], [1061, -224], [1046, -100], [1037, 2], [1061, 224], [913, 302], [766, 369], [647, 416], [492, 458], [352, 501], [246, 538], [119, 619], [-40, 620], [-17, 454], [-8, 291], [-4, 123]]
  reference: [441, 0]
robots:
  - {center: [1083, 371], radius: 124}
  - {center: [-150, 341], radius: 124}
  - {center: [441, -639], radius: 124}
