# A hexagonal ring (circumradius 2, hole of circumradius 1) around one robot of radius 1/2 in its
# hole. The hole turns about its own centre, the reference point, so at every orientation the
# reference point reaches exactly the circumradius of the hole eroded by the robot's radius:
# (sqrt(3)/2 - 1/2) * 2/sqrt(3) = 1 - 1/sqrt(3) = 0.42265 (the proof's own bounds: at most 0.67).
name: hexagonal ring around a robot in its hole
expected_verdict: caged
object:
  vertices: [[2, 0], [1, 1.7320508], [-1, 1.7320508], [-2, 0], [-1, -1.7320508], [1, -1.7320508]]
  holes: [[[1, 0], [0.5, 0.8660254], [-0.5, 0.8660254], [-1, 0], [-0.5, -0.8660254], [0.5, -0.8660254]]]
  reference: [0, 0]
robots:
  - {center: [0, 0], radius: 0.5}
