# Piece 4 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 8 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 4 in 8 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [33.96, -142.915], [77, -268], [89, -388], [-826, -439], [-824, -598], [39, -607], [169, -650], [209, -800], [251, -940], [371, -924], [354, -726], [348, -610], [350, -412], [360, -264], [382, -94], [488.691229, 232.112814], [352, 54], [217, 0]]
  reference: [-2, -420]
robots:
  - {center: [526, -315], radius: 131}
  - {center: [532, 379], radius: 131}
  - {center: [-106, 100], radius: 131}
  - {center: [-239, -261], radius: 131}
  - {center: [-996, -618], radius: 131}
  - {center: [-223, -751], radius: 131}
  - {center: [103, -950], radius: 131}
  - {center: [514, -765], radius: 131}
