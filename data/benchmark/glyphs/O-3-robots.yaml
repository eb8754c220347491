# Glyph 'O' of DejaVu Sans (fonts-dejavu-core; Bitstream Vera / DejaVu font licence,
# which allows copying and redistribution), its TrueType outline as SVG path data in font
# units, among 3 robots placed by the rule of tools/bench/glyph_scenes.py.
version: 1
name: glyph "O" in 3 robots
expected_verdict: caged
object:
  path: "M807 1356Q587 1356 457.5 1192.0Q328 1028 328 745Q328 463 457.5 299.0Q587 135 807 135Q1027 135 1155.5 299.0Q1284 463 1284 745Q1284 1028 1155.5 1192.0Q1027 1356 807 1356ZM807 1520Q1121 1520 1309.0 1309.5Q1497 1099 1497 745Q1497 392 1309.0 181.5Q1121 -29 807 -29Q492 -29 303.5 181.0Q115 391 115 745Q115 1099 303.5 1309.5Q492 1520 807 1520Z"
  reference: [806, 745]
robots:
  - {center: [1613, 1211], radius: 155}
  - {center: [0, 1211], radius: 155}
  - {center: [806, -236], radius: 155}
