# A missed closure of the decentralized test, shrunk by cagecheck crosscheck from
# cagecheck generate --family all --seed 1 (file 21): the small robot in the hole holds the
# object, which the neighbour-pair test cannot see; verify proves it caged.
version: 1
name: "holed seed 1 #21 (shrunk)"
expected_verdict: caged
object:
  vertices: [[1.4582, 0.0351], [-0.9129, 1.1376], [0.0297, -1.4583]]
  holes:
    - [[-0.2826, -0.4894], [-0.2826, 0.4894], [0.5651, 0]]
  reference: ["-12041717831/448620980000", "933173126201/26917258800000"]
robots:
  - {center: [-1.2621, 2.3802], radius: 0.2116}
  - {center: [0, 0], radius: 0.2188}
