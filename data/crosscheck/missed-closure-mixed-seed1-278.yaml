# A missed closure of the decentralized test on a convex object: three robots of unequal radii
# around a hexagon. The pair (robot 1, robot 2) is open at the samples from 103 to 108 degrees and
# 180 degrees on (12 samples, still open at 0.1 degree), so the test says open; yet verify proves
# a cage in which the object can only turn within [-9.8, 43.4] degrees of its pose, so those
# orientations are never reached. From the study (docs/crosscheck.md): cagecheck crosscheck
# --generate mixed --seed 1, scene 278, shrunk to 3 robots and 6 vertices.
version: 1
name: "mixed seed 1 #278 (shrunk)"
expected_verdict: caged
object:
  vertices: [[1.08, 0.1384], [0.5173, 0.9581], [-0.5286, 0.9519], [-1.0802, 0.1363], [-0.5873, -0.9168], [0.6038, -0.906]]
  reference: ["5083312973/9204445980000", "374877405301/18408891960000"]
robots:
  - {center: [-0.7481, 1.4498], radius: 0.4694}
  - {center: [-1.2893, -0.8825], radius: 0.5786}
  - {center: [1.5493, -0.0582], radius: 0.5056}
