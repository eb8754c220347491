# A square in a U of walls 4 wide, its opening plugged by one robot of radius 1 (issue 36, item
# 3). Shrinking the robot proves no more than its radius: with any of it left, the gaps beside it
# are narrower than the square, and dropped, the square slides straight out. Moving the robot
# straight up frees the square only once it has cleared the walls (`margin` alone: at most 21/8);
# moved sideways by 1, it leaves a gap of exactly 2 beside it, as wide as the square, which slides
# out touching (`margin --per-robot`: at most 1, and then the common bound too).
version: 1
name: square in a U of walls, plugged by one robot
expected_verdict: caged
object:
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
robots:
  - {center: [0, "11/5"], radius: 1}
obstacles:
  - vertices: [["-23/10", "-3/2"], [-2, "-3/2"], [-2, "5/2"], ["-23/10", "5/2"]]
  - vertices: [[2, "-3/2"], ["23/10", "-3/2"], ["23/10", "5/2"], [2, "5/2"]]
  - vertices: [["-23/10", "-3/2"], ["23/10", "-3/2"], ["23/10", "-6/5"], ["-23/10", "-6/5"]]
