# Piece 6 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 8 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 6 in 8 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [-4, -123], [-8, -291], [-17, -454], [-40, -620], [119, -619], [246, -538], [352, -501], [492, -458], [647, -416], [766, -369], [913, -302], [1061, -224], [1046, -100], [1037, 2], [1061, 224], [913, 302], [766, 369], [647, 416], [492, 458], [352, 501], [246, 538], [119, 619], [-40, 620], [-17, 454], [-8, 291], [-4, 123]]
  reference: [441, 0]
robots:
  - {center: [1212, 153], radius: 124}
  - {center: [796, 531], radius: 124}
  - {center: [308, 667], radius: 124}
  - {center: [-163, 404], radius: 124}
  - {center: [-165, -121], radius: 124}
  - {center: [-65, -757], radius: 124}
  - {center: [562, -610], radius: 124}
  - {center: [1039, -399], radius: 124}
