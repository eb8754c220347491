# A curved ring (an outline and a hole, both drawn with quadratic Bezier curves) around one robot
# of radius 1/2 in its hole: the hole is a rounded square (its curve from 1 to 1.06 from the
# centre), so the ring moves less than 0.57 before its edge meets the robot, and with the
# threshold 3/4 it is caged; the inner polygons' hole is a little larger than the curve's, and
# still within the threshold.
version: 1
name: curved ring around a robot
expected_verdict: caged
object:
  path: "M 2 0 Q 2 2 0 2 Q -2 2 -2 0 Q -2 -2 0 -2 Q 2 -2 2 0 Z M 1 0 Q 1 1 0 1 Q -1 1 -1 0 Q -1 -1 0 -1 Q 1 -1 1 0 Z"
  reference: [0, 0]
robots:
  - {center: [0, 0], radius: 0.5}
threshold: "3/4"
