# Regression (issue 18): verify said `caged` ("within [-11.25, 11.25] deg") for this escape. A 6x6
# plate with a 2x2 cavity and a 0.2-wide channel from it to the top edge sits around a fixed bar
# 1.8 x 0.1 across the cavity. The bar's circumradius (0.901) is under 1, so the plate spins about
# it; turned 90 degrees, the channel lies along the bar and the plate slides off. At 32 arcs the
# outer model eroded the bar's triangles by an epsilon above their inradius, which gave a larger,
# reflected triangle instead of nothing: it blocked the very turn the escape needs.
version: 1
name: keyhole-plate
expected_verdict: escapes
object:
  vertices: [[-3, -3], [3, -3], [3, 3], ["1/10", 3], ["1/10", 1], [1, 1], [1, -1], [-1, -1],
             [-1, 1], ["-1/10", 1], ["-1/10", 3], [-3, 3]]
  reference: [0, 0]
robots: []
obstacles:
  - vertices: [["-9/10", "-1/20"], ["9/10", "-1/20"], ["9/10", "1/20"], ["-9/10", "1/20"]]
