# The object of the paper's Fig. 10 and 11 experiments alone: the simulator scatters the robots
# (cagecheck simulate --scatter N --seed S; docs/simulation.md). The same six-lobed star as
# data/paper/, star-shaped about its centroid (its reference point).
name: the star of the paper's experiments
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
robots: []
