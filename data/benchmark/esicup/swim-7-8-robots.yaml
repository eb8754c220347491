# Piece 7 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 8 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 7 in 8 robots
expected_verdict: caged
object:
  vertices: [[-76, -85], [-178, -200], [-270, -306], [-412, -374], [-958, -383], [-954, -543], [-366, -560], [-269, -659], [-90, -708], [-4, -539], [40, -443], [94, -312], [140.238095, -190.31746], [189, -42], [4.52434, 5.060117]]
  reference: [-278, -393]
robots:
  - {center: [241, -290], radius: 115}
  - {center: [67, 123], radius: 115}
  - {center: [-323, -167], radius: 115}
  - {center: [-510, -238], radius: 115}
  - {center: [-1105, -557], radius: 115}
  - {center: [-474, -687], radius: 115}
  - {center: [-193, -822], radius: 115}
  - {center: [109, -652], radius: 115}
