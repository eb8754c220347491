# Piece 0 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 8 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 0 in 8 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [-5, -321], [1, -642], [151, -660], [259, -691], [423, -738], [547, -770], [680, -801], [858, -837], [988, -682], [1075, -620], [1211, -553], [1319, -527], [1481, -526], [1597, -540], [1737, -564], [1719, -440], [1708, -317], [1718, -194], [1736, -70], [1596, -95], [1480, -109], [1318, -109], [1210, -83], [1074, -17], [986, 45], [856, 199], [678, 162], [545, 131], [421, 98], [257, 50], [149, 19]]
  reference: [767, -319]
robots:
  - {center: [1955, -83], radius: 174}
  - {center: [1131, 226], radius: 174}
  - {center: [626, 388], radius: 174}
  - {center: [-14, 203], radius: 174}
  - {center: [-230, -517], radius: 174}
  - {center: [349, -945], radius: 174}
  - {center: [913, -1053], radius: 174}
  - {center: [1374, -725], radius: 174}
