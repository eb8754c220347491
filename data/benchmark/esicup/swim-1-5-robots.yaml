# Piece 1 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 5 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 1 in 5 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [8, -148], [26.962264, -299.698113], [68.443477, -462.432101], [179, -449], [288, -446], [401, -463], [548, -497], [764.01571, -545.561671], [805, -350], [887, -196], [755, -176], [655, -155], [523, -121], [272, -52], [117.453306, -11.877301]]
  reference: [403, -276]
robots:
  - {center: [939, -102], radius: 89}
  - {center: [403, 31], radius: 89}
  - {center: [-105, -111], radius: 89}
  - {center: [201, -554], radius: 89}
  - {center: [662, -633], radius: 89}
