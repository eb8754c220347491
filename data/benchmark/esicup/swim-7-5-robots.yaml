# Piece 7 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 5 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 7 in 5 robots
expected_verdict: caged
object:
  vertices: [[-76, -85], [-178, -200], [-270, -306], [-412, -374], [-958, -383], [-954, -543], [-366, -560], [-269, -659], [-90, -708], [-4, -539], [40, -443], [94, -312], [140.238095, -190.31746], [189, -42], [4.52434, 5.060117]]
  reference: [-278, -393]
robots:
  - {center: [275, -213], radius: 115}
  - {center: [-278, -118], radius: 115}
  - {center: [-727, -247], radius: 115}
  - {center: [-489, -683], radius: 115}
  - {center: [17, -799], radius: 115}
