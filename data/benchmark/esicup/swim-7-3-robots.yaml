# Piece 7 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 3 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 7 in 3 robots
expected_verdict: escapes
object:
  vertices: [[-76, -85], [-178, -200], [-270, -306], [-412, -374], [-958, -383], [-954, -543], [-366, -560], [-269, -659], [-90, -708], [-4, -539], [40, -443], [94, -312], [140.238095, -190.31746], [189, -42], [4.52434, 5.060117]]
  reference: [-278, -393]
robots:
  - {center: [322, -47], radius: 115}
  - {center: [-539, -242], radius: 115}
  - {center: [-278, -803], radius: 115}
