# Piece 0 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 5 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 0 in 5 robots
expected_verdict: caged
object:
  vertices: [[0, 0], [-5, -321], [1, -642], [151, -660], [259, -691], [423, -738], [547, -770], [680, -801], [858, -837], [988, -682], [1075, -620], [1211, -553], [1319, -527], [1481, -526], [1597, -540], [1737, -564], [1719, -440], [1708, -317], [1718, -194], [1736, -70], [1596, -95], [1480, -109], [1318, -109], [1210, -83], [1074, -17], [986, 45], [856, 199], [678, 162], [545, 131], [421, 98], [257, 50], [149, 19]]
  reference: [767, -319]
robots:
  - {center: [1910, 52], radius: 174}
  - {center: [767, 413], radius: 174}
  - {center: [-222, 2], radius: 174}
  - {center: [320, -934], radius: 174}
  - {center: [1153, -850], radius: 174}
