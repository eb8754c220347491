# Regression: verify answered undecided (arc limit 1024) before the turn-then-slide plan; the object
# turns -30 degrees in place and slides out between two robots (cagecheck crosscheck --generate ring
# --seed 1 --first 39 --count 1).
version: 1
name: "ring seed 1 #39: escapes after a turn in place"
expected_verdict: escapes
object:
  vertices: [[1.0941, -0.1059], [0.4346, 1.0096], [-1.0515, -0.3202], [-0.0379, -1.0985]]
  reference: ["3760651583/40943357500", "-466033568747/4421882610000"]
robots:
  - {center: [1.1476, 1.2236], radius: 0.3046}
  - {center: [-0.4231, 1.6632], radius: 0.3046}
  - {center: [-1.6816, 0.3757], radius: 0.3046}
  - {center: [-1.2722, -1.1037], radius: 0.3046}
  - {center: [0.176, -1.6387], radius: 0.3046}
  - {center: [1.5396, -0.6265], radius: 0.3046}
