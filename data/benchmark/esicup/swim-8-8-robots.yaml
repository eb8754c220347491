# Piece 8 of the ESICUP data set SWIM (garment pieces; see
# data/benchmark/README.md for the source and licence),
# among 8 robots placed by the rule of tools/bench/robot_placement.py.
version: 1
name: swim piece 8 in 8 robots
expected_verdict: caged
object:
  vertices: [[-135.873563, -80.448276], [-238.052817, -203.06338], [-240.878156, -366.933041], [-197.360681, -485.880805], [-114.328444, -625.617985], [-32.885135, -555.033784], [58.285714, -445], [118.142857, -305.333333], [108.699029, -151.084142], [7.1138, 13.387181]]
  reference: [-63, -296]
robots:
  - {center: [199, -244], radius: 64}
  - {center: [120, -22], radius: 64}
  - {center: [-126, 21], radius: 64}
  - {center: [-296, -140], radius: 64}
  - {center: [-324, -348], radius: 64}
  - {center: [-241, -563], radius: 64}
  - {center: [3, -628], radius: 64}
  - {center: [152, -440], radius: 64}
