# A bar held at four offset contacts: the contact normals block every translation, but a turn
# counter-clockwise moves every contact apart at first order; after it the bar escapes.
# Undecided at 4096 arcs before the exact rule for turning out of a contact (issue 18, item 7).
expected_verdict: escapes
name: bar wedged at four offset contacts, freed by a turn
object:
  vertices: [[-1, "-1/10"], [1, "-1/10"], [1, "1/10"], [-1, "1/10"]]
  reference: [0, 0]
robots:
  - {center: ["-4/5", "3/5"], radius: "1/2"}
  - {center: ["4/5", "-3/5"], radius: "1/2"}
  - {center: ["13/10", "2/25"], radius: "3/10"}
  - {center: ["-13/10", "-2/25"], radius: "3/10"}
