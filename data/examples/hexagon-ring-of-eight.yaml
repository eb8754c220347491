# A regular hexagon (circumradius 1, width sqrt 3) in a ring of eight robots of radius 1/2,
# the gaps between neighbours 0.9 of the hexagon's width: caged, the hexagon turning freely
# inside. The scene of the caging-region benchmark (tools/bench/region_bench.cpp), as
# hexagon_ring_scene(8, 0.9) builds it (coordinates to 6 decimals).
name: hexagon in a ring of eight robots, gap/width 0.9
expected_verdict: caged
object:
  reference: [0, 0]
  vertices:
    - [1, 0]
    - [0.5, 0.866025]
    - [-0.5, 0.866025]
    - [-1, 0]
    - [-0.5, -0.866025]
    - [0.5, -0.866025]
robots:
  - {center: [3.339115, 0.167095], radius: 0.5}
  - {center: [2.242957, 2.479265], radius: 0.5}
  - {center: [-0.167095, 3.339115], radius: 0.5}
  - {center: [-2.479265, 2.242957], radius: 0.5}
  - {center: [-3.339115, -0.167095], radius: 0.5}
  - {center: [-2.242957, -2.479265], radius: 0.5}
  - {center: [0.167095, -3.339115], radius: 0.5}
  - {center: [2.479265, -2.242957], radius: 0.5}
