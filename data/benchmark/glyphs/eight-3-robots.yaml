# Glyph '8' of DejaVu Sans (fonts-dejavu-core; Bitstream Vera / DejaVu font licence,
# which allows copying and redistribution), its TrueType outline as SVG path data in font
# units, among 3 robots placed by the rule of tools/bench/glyph_scenes.py.
version: 1
name: glyph "8" in 3 robots
expected_verdict: escapes
object:
  path: "M651 709Q507 709 424.5 632.0Q342 555 342 420Q342 285 424.5 208.0Q507 131 651 131Q795 131 878.0 208.5Q961 286 961 420Q961 555 878.5 632.0Q796 709 651 709ZM449 795Q319 827 246.5 916.0Q174 1005 174 1133Q174 1312 301.5 1416.0Q429 1520 651 1520Q874 1520 1001.0 1416.0Q1128 1312 1128 1133Q1128 1005 1055.5 916.0Q983 827 854 795Q1000 761 1081.5 662.0Q1163 563 1163 420Q1163 203 1030.5 87.0Q898 -29 651 -29Q404 -29 271.5 87.0Q139 203 139 420Q139 563 221.0 662.0Q303 761 449 795ZM375 1114Q375 998 447.5 933.0Q520 868 651 868Q781 868 854.5 933.0Q928 998 928 1114Q928 1230 854.5 1295.0Q781 1360 651 1360Q520 1360 447.5 1295.0Q375 1230 375 1114Z"
  reference: [651, 732]
robots:
  - {center: [1303, 1108], radius: 155}
  - {center: [-1, 1108], radius: 155}
  - {center: [651, -236], radius: 155}
