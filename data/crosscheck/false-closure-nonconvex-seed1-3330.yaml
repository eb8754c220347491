# A false closure of the decentralized test (closed sampled every 1 and every 0.1 degree, and by
# the min-width rule), yet verify proves an escape (witness of 12 poses, validated) that turns the
# object by up to 28 degrees: four robots around a square with a deep V-notch cut into its right
# side. From the study (docs/crosscheck.md): cagecheck crosscheck --generate nonconvex --seed 1,
# scene 3330, shrunk to 4 robots and 5 vertices (the fewest robots among its 316 false closures).
version: 1
name: "nonconvex seed 1 #3330 (shrunk)"
expected_verdict: escapes
object:
  vertices: [[-1.4103, -1.4103], [1.4103, -1.4103], [-0.8015, 0.8015], [1.4103, 1.4103], [-1.4103, 1.4103]]
  reference: ["-60459553/387690000", 0]
robots:
  - {center: [-1.8002, 1.3487], radius: 0.2621}
  - {center: [-1.3897, -1.8393], radius: 0.2621}
  - {center: [1.8773, -1.2806], radius: 0.2621}
  - {center: [1.4415, 1.8668], radius: 0.2621}
