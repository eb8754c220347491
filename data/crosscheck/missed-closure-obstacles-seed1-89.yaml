# A missed closure of the decentralized test on a convex object, made by walls: two small robots
# and two walls around a pentagon. The test leaves obstacles out (docs/cli.md), sees two robots
# far apart, and finds their pair open at all 360 samples, so it says open; verify proves a cage
# (128 arcs), in which the object may turn a full circle and its reference point moves at most
# 1.51. With the walls removed the object slides straight out. From the study
# (docs/crosscheck.md, "Obstacles"): cagecheck crosscheck --generate obstacles --seed 1, scene 89,
# shrunk from 4 robots to 2 (all 5 vertices are needed; the study's shrinker kept walls, but
# without either wall the object slides straight out).
version: 1
name: "obstacles seed 1 #89 (shrunk)"
expected_verdict: caged
object:
  vertices: [[0.8875, -0.1208], [0.1729, 0.8789], [-0.7321, 0.516], [-0.5099, -0.7364], [0.0469, -0.8945]]
  reference: ["-23727068399/5421962910000", "-24684440331/1807320970000"]
robots:
  - {center: [-0.7015, 0.9894], radius: 0.1646}
  - {center: [0.5637, -1.0766], radius: 0.1646}
obstacles:
  - vertices: [[1.7708, -0.4426], [0.9031, 1.5862], [0.7551, 1.5229], [1.6228, -0.5059]]
  - vertices: [[-1.903, 0.4105], [-0.5448, -1.869], [-0.3204, -1.7353], [-1.6786, 0.5442]]
