# Glyph 'A' of DejaVu Sans (fonts-dejavu-core; Bitstream Vera / DejaVu font licence,
# which allows copying and redistribution), its TrueType outline as SVG path data in font
# units, among 5 robots placed by the rule of tools/bench/glyph_scenes.py.
version: 1
name: glyph "A" in 5 robots
expected_verdict: caged
object:
  path: "M700 1294 426 551H975ZM586 1493H815L1384 0H1174L1038 383H365L229 0H16Z"
  reference: [700, 705]
robots:
  - {center: [1259, 886], radius: 149}
  - {center: [700, 1692], radius: 149}
  - {center: [142, 886], radius: 149}
  - {center: [56, -181], radius: 149}
  - {center: [1344, -181], radius: 149}
