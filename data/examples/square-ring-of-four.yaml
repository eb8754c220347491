# A square of side 2 in a ring of four unit robots at distance 5/2 (docs/cli.md, margin): the
# gaps between neighbouring discs, 5/2 sqrt 2 - 2 = 1.54, are narrower than the square's width 2.
# Its robustness margin is 2 - 5/4 sqrt 2 = 0.2322: shrinking every robot by more, or moving two
# neighbours apart by more each, lets it out.
name: square in a ring of four
expected_verdict: caged
object:
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
robots:
  - {center: ["5/2", 0], radius: 1}
  - {center: [0, "5/2"], radius: 1}
  - {center: ["-5/2", 0], radius: 1}
  - {center: [0, "-5/2"], radius: 1}
