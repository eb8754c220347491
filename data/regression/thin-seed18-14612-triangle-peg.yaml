# Regression (issue 18): the smallest scene the property "no cage at coarse arcs where an
# RRT-Connect witness validates" found before the erosion was fixed (thin seed 18 #14612, its two
# far robots removed: they play no part). An 11.3-wide plate with a pentagonal hole around a fixed
# triangular peg; turning about the peg moves the reference point beyond the threshold. At 8
# arcs the outer model eroded the triangle into a larger, reflected one and verify said `caged`
# (within +-45 degrees); RRT-Connect's witness passes the validator. Correct: escapes (128 arcs).
version: 1
name: "thin seed 18 #14612: a triangular peg in a pentagonal hole"
expected_verdict: escapes
object:
  vertices: [[-5.6307, -5.6307], [5.6307, -5.6307], [5.6307, 5.6307], [-5.6307, 5.6307]]
  holes:
    - [[1.465, 0.1587], [0.6036, -1.3442], [-1.0919, -0.9895], [-1.2785, 0.7327], [0.3018, 1.4423]]
  reference: [0.4088, 0.453]
robots: []
obstacles:
  - vertices: [[0.0674, 0.8774], [-0.7935, -0.3804], [0.7262, -0.497]]
threshold: 1.0181
