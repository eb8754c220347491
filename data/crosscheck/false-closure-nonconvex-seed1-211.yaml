# A false closure of the decentralized test (sampled every 1 and every 0.1 degree): every neighbour
# pair is closed at every sample, yet verify proves an escape (witness validated): the object turns
# and slides out between robots 2 and 3. From the study (docs/crosscheck.md): cagecheck crosscheck
# --generate nonconvex --seed 1, scene 211, shrunk to 5 robots and 5 vertices.
version: 1
name: "nonconvex seed 1 #211 (shrunk)"
expected_verdict: escapes
object:
  vertices: [[-1.2374, -1.2374], [1.2374, -1.2374], [-0.7462, 0.7462], [1.2374, 1.2374], [-1.2374, 1.2374]]
  reference: ["-1988559/17831000", 0]
robots:
  - {center: [-0.0187, 2.3119], radius: 0.2893}
  - {center: [-2.2385, 0.7724], radius: 0.2893}
  - {center: [-1.437, -1.8087], radius: 0.2893}
  - {center: [1.4825, -1.8064], radius: 0.2893}
  - {center: [2.0939, 0.948], radius: 0.2893}
