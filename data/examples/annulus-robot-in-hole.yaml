# A 4x4 square annulus with a robot of radius 1/2 in its 2x2 hole: the reference point (the
# centroid, at the origin) can move within [-1/2, 1/2]^2, at most sqrt(1/2) from where it is.
name: annulus with a robot in its hole
expected_verdict: caged
object:
  vertices: [[-2, -2], [2, -2], [2, 2], [-2, 2]]
  holes: [[[-1, -1], [1, -1], [1, 1], [-1, 1]]]
robots:
  - {center: [0, 0], radius: "1/2"}
