# Piece 5 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 3 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 5 in 3 robots
expected_verdict: caged
object:
  vertices: [[0, -7.222222], [129.8, -36.066667], [306.884615, 22.961538], [495, 110], [616, 172], [737, 238], [855, 290], [959, 313], [1071, 306], [1275, 255], [1260, 394], [1250, 499], [1260, 606], [1275, 745], [1071, 694], [959, 687], [855, 710], [737, 762], [616, 828], [495, 890], [306.884615, 977.038462], [129.8, 1036.066667], [0, 1007.222222]]
  reference: [502, 500]
robots:
  - {center: [1102, 847], radius: 128}
  - {center: [-148, 875], radius: 128}
  - {center: [502, -57], radius: 128}
