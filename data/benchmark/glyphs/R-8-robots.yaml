# Glyph 'R' of DejaVu Sans (fonts-dejavu-core; Bitstream Vera / DejaVu font licence,
# which allows copying and redistribution), its TrueType outline as SVG path data in font
# units, among 8 robots placed by the rule of tools/bench/glyph_scenes.py.
version: 1
name: glyph "R" in 8 robots
expected_verdict: caged
object:
  path: "M909 700Q974 678 1035.5 606.0Q1097 534 1159 408L1364 0H1147L956 383Q882 533 812.5 582.0Q743 631 623 631H403V0H201V1493H657Q913 1493 1039.0 1386.0Q1165 1279 1165 1063Q1165 922 1099.5 829.0Q1034 736 909 700ZM403 1327V797H657Q803 797 877.5 864.5Q952 932 952 1063Q952 1194 877.5 1260.5Q803 1327 657 1327Z"
  reference: [663, 867]
robots:
  - {center: [1351, 1004], radius: 149}
  - {center: [1130, 1566], radius: 149}
  - {center: [500, 1688], radius: 149}
  - {center: [36, 1286], radius: 149}
  - {center: [6, 736], radius: 149}
  - {center: [35, -72], radius: 149}
  - {center: [755, 404], radius: 149}
  - {center: [1356, 404], radius: 149}
