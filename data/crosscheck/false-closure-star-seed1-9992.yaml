# A false closure of the decentralized test (closed sampled every 1 and every 0.1 degree; open by
# the min-width rule), yet verify proves an escape (witness of 34 poses, validated) that turns the
# object by up to 13 degrees and slides it out between robots 1 and 2: four robots around what
# remains of a star after shrinking, a five-vertex arrow. From the study (docs/crosscheck.md):
# cagecheck crosscheck --generate star --seed 1, scene 9992, shrunk to 4 robots and 5 vertices
# (with #3512, the fewest among its 106 false closures).
version: 1
name: "star seed 1 #9992 (shrunk)"
expected_verdict: escapes
object:
  vertices: [[0.5053, 0.7509], [-0.8655, -0.0157], [-0.4819, -0.7309], [0.0011, -0.3876], [0.505, -0.8176]]
  reference: ["126042201221/6350982660000", "-2858682877/577362060000"]
robots:
  - {center: [-1.0739, -0.7474], radius: 0.2842}
  - {center: [0.7716, -1.0511], radius: 0.2842}
  - {center: [0.9953, 0.859], radius: 0.2842}
  - {center: [-0.902, 0.9495], radius: 0.2842}
