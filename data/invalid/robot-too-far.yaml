# expect: robot-too-far.yaml:6:5: robots[1]: the robot lies 2e+13 times the object's extent from the reference point
object:
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
robots:
  - {center: [3, 0], radius: 1}
  - {center: [2e13, 0], radius: 1}
