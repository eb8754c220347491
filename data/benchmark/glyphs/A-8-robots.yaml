# Glyph 'A' of DejaVu Sans (fonts-dejavu-core; Bitstream Vera / DejaVu font licence,
# which allows copying and redistribution), its TrueType outline as SVG path data in font
# units, among 8 robots placed by the rule of tools/bench/glyph_scenes.py.
version: 1
name: glyph "A" in 8 robots
expected_verdict: caged
object:
  path: "M700 1294 426 551H975ZM586 1493H815L1384 0H1174L1038 383H365L229 0H16Z"
  reference: [700, 705]
robots:
  - {center: [1281, 821], radius: 149}
  - {center: [1089, 1287], radius: 149}
  - {center: [509, 1663], radius: 149}
  - {center: [204, 1036], radius: 149}
  - {center: [56, 577], radius: 149}
  - {center: [119, -165], radius: 149}
  - {center: [803, 188], radius: 149}
  - {center: [1505, 167], radius: 149}
