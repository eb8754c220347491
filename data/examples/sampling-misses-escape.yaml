# Four robots (radius 0.6) at distance 2.0 around the six-lobed star of the paper scenarios.
# Every slice sampled every 5 degrees is bounded, and the paper's sampled test at 72 slices calls
# it closed; it is not: `cagecheck verify` finds and validates an escape that turns and slips
# between two robots at orientations between the samples (sampled mode at 360 slices sees it).
name: star that escapes between 5-degree samples
expected_verdict: escapes
object:
  vertices:
    - [0.995, 0.1]
    - [0.503, 0.362]
    - [0.411, 0.912]
    - [-0.062, 0.617]
    - [-0.584, 0.812]
    - [-0.565, 0.255]
    - [-0.995, -0.1]
    - [-0.503, -0.362]
    - [-0.411, -0.912]
    - [0.062, -0.617]
    - [0.584, -0.812]
    - [0.565, -0.255]
robots:
  - {center: [1.984, 0.25], radius: 0.6}
  - {center: [-0.25, 1.984], radius: 0.6}
  - {center: [-1.984, -0.25], radius: 0.6}
  - {center: [0.25, -1.984], radius: 0.6}
