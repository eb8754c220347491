# A bar (4 x 0.4) held by six robots of radius 1/2: two at its ends, four above and below it near
# the ends. It can shift and turn a little, never a full circle: a cage with bounded rotation
# (the paper's Fig. 7b).
name: bar in a cage that bounds its rotation
expected_verdict: caged
object:
  vertices: [[-2, -0.2], [2, -0.2], [2, 0.2], [-2, 0.2]]
robots:
  - {center: [2.6, 0], radius: 0.5}
  - {center: [-2.6, 0], radius: 0.5}
  - {center: [1.5, 0.8], radius: 0.5}
  - {center: [-1.5, 0.8], radius: 0.5}
  - {center: [1.5, -0.8], radius: 0.5}
  - {center: [-1.5, -0.8], radius: 0.5}
