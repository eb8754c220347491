# A square of side 2 with four robots of radius 1 touching the midpoints of its sides: it can
# neither translate (each robot blocks one direction) nor turn (a turned side comes closer to
# the robot's centre). A grasp, not a cage: `verify` answers immobilized (exit code 4).
name: square immobilized by four touching robots
expected_verdict: immobilized
object:
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
robots:
  - {center: [2, 0], radius: 1}
  - {center: [0, 2], radius: 1}
  - {center: [-2, 0], radius: 1}
  - {center: [0, -2], radius: 1}
