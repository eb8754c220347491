# Wang & Kumar, Fig. 11 (stage V): the four robots after the search, in object closure.
# The paper gives no coordinates. The stage IV formation moved in to distance 2.0: every slice
# sampled every 5 degrees is bounded, while the star still turns freely inside the formation.
name: paper fig. 11, four robots in object closure (stage V)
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
