# Piece 2 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 3 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 2 in 3 robots
expected_verdict: escapes
object:
  vertices: [[-159, -185], [-328, -228], [-474, -262], [-694.846154, -307.571429], [-806.645161, -359.478111], [-532, -384], [-408, -400], [-215, -443], [-77, -501], [130, -620], [264, -589], [477.871841, -543.849278], [652.512195, -485.041812], [766, -431], [893, -362], [1115, -258], [1125, -131], [1133, -7], [940, 23], [792, 45], [680, 59], [524, 70], [357.526316, 70], [181, 44], [0.952833, 4.181876]]
  reference: [341, -247]
robots:
  - {center: [1144, 216], radius: 194}
  - {center: [-254, 97], radius: 194}
  - {center: [341, -831], radius: 194}
