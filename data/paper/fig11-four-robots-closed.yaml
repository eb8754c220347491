# Wang & Kumar, Fig. 11 (stage V): the four robots after the search, in object closure.
# The paper gives no coordinates. The stage IV formation moved in to distance 1.9: caged (proven
# by `cagecheck verify`), while the star still turns a full circle inside the formation.
name: paper fig. 11, four robots in object closure (stage V)
expected_verdict: caged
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
  - {center: [1.885, 0.238], radius: 0.6}
  - {center: [-0.238, 1.885], radius: 0.6}
  - {center: [-1.885, -0.238], radius: 0.6}
  - {center: [0.238, -1.885], radius: 0.6}
