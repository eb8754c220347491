# Glyph 'P' of DejaVu Sans (fonts-dejavu-core; Bitstream Vera / DejaVu font licence,
# which allows copying and redistribution), its TrueType outline as SVG path data in font
# units, among 3 robots placed by the rule of tools/bench/glyph_scenes.py.
version: 1
name: glyph "P" in 3 robots
expected_verdict: escapes
object:
  path: "M403 1327V766H657Q798 766 875.0 839.0Q952 912 952 1047Q952 1181 875.0 1254.0Q798 1327 657 1327ZM201 1493H657Q908 1493 1036.5 1379.5Q1165 1266 1165 1047Q1165 826 1036.5 713.0Q908 600 657 600H403V0H201Z"
  reference: [600, 946]
robots:
  - {center: [1300, 1350], radius: 149}
  - {center: [29, 1276], radius: 149}
  - {center: [600, 401], radius: 149}
