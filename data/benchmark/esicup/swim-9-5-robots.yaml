# Piece 9 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 5 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 9 in 5 robots
expected_verdict: caged
object:
  vertices: [[-175.388889, -72.479532], [-304, -151], [-407, -193], [-510, -208], [-673, -192], [-790, -169], [-990, -124], [-1029, -292], [-760, -353], [-531, -404], [-413, -430], [-288, -510], [-252, -700], [-252, -862], [-274, -1015], [-533, -1157], [-762, -1207], [-1031, -1267], [-993, -1435], [-793, -1391], [-675, -1368], [-512, -1353], [-409, -1368], [-307, -1411], [-180.411765, -1488.285449], [6.421687, -1568.918833], [319, -1499], [270, -1290], [248, -1143], [241, -922], [242, -782], [242, -642], [246, -494], [257, -358], [322, -65], [15.847507, 8.041056]]
  reference: [-169, -782]
robots:
  - {center: [442, -583], radius: 158}
  - {center: [-169, 141], radius: 158}
  - {center: [-452, -690], radius: 158}
  - {center: [-744, -1573], radius: 158}
  - {center: [443, -1624], radius: 158}
