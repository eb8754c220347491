# An equilateral triangle (circumradius 1) held by three robots of radius 1/2 facing the middles
# of its sides, 0.05 clear of them: it shifts a little and turns about 18 degrees each way before
# a corner meets a robot. A cage with bounded rotation whose bounds the proof leaves loose (at
# its 56 arcs: turns within 19.7 degrees, moves at most 0.30) and verify tightens (0.10).
name: triangle held by three robots
expected_verdict: caged
object:
  vertices: [[1, 0], [-0.5, 0.8660254], [-0.5, -0.8660254]]
robots:
  - {center: [-1.05, 0], radius: 0.5}
  - {center: [0.525, 0.9093267], radius: 0.5}
  - {center: [0.525, -0.9093267], radius: 0.5}
