# Glyph 'B' of DejaVu Sans (fonts-dejavu-core; Bitstream Vera / DejaVu font licence,
# which allows copying and redistribution), its TrueType outline as SVG path data in font
# units, among 5 robots placed by the rule of tools/bench/glyph_scenes.py.
version: 1
name: glyph "B" in 5 robots
expected_verdict: caged
object:
  path: "M403 713V166H727Q890 166 968.5 233.5Q1047 301 1047 440Q1047 580 968.5 646.5Q890 713 727 713ZM403 1327V877H702Q850 877 922.5 932.5Q995 988 995 1102Q995 1215 922.5 1271.0Q850 1327 702 1327ZM201 1493H717Q948 1493 1073.0 1397.0Q1198 1301 1198 1124Q1198 987 1134.0 906.0Q1070 825 946 805Q1095 773 1177.5 671.5Q1260 570 1260 418Q1260 218 1124.0 109.0Q988 0 737 0H201Z"
  reference: [682, 737]
robots:
  - {center: [1340, 951], radius: 149}
  - {center: [682, 1692], radius: 149}
  - {center: [12, 955], radius: 149}
  - {center: [70, -106], radius: 149}
  - {center: [1250, -44], radius: 149}
