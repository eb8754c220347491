# Wang & Kumar, Fig. 10 (stage IV/V): twenty robots around a star-shaped object.
# The paper gives no coordinates; this is the formation at the end of the approach, robots
# evenly spaced on a ring of radius 1.45 around a six-lobed star (outer radius 1, inner 0.62).
name: paper fig. 10, twenty robots around a star-shaped object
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
  - {center: [1.45, 0], radius: 0.15}
  - {center: [1.379, 0.448], radius: 0.15}
  - {center: [1.173, 0.852], radius: 0.15}
  - {center: [0.852, 1.173], radius: 0.15}
  - {center: [0.448, 1.379], radius: 0.15}
  - {center: [0, 1.45], radius: 0.15}
  - {center: [-0.448, 1.379], radius: 0.15}
  - {center: [-0.852, 1.173], radius: 0.15}
  - {center: [-1.173, 0.852], radius: 0.15}
  - {center: [-1.379, 0.448], radius: 0.15}
  - {center: [-1.45, 0], radius: 0.15}
  - {center: [-1.379, -0.448], radius: 0.15}
  - {center: [-1.173, -0.852], radius: 0.15}
  - {center: [-0.852, -1.173], radius: 0.15}
  - {center: [-0.448, -1.379], radius: 0.15}
  - {center: [0, -1.45], radius: 0.15}
  - {center: [0.448, -1.379], radius: 0.15}
  - {center: [0.852, -1.173], radius: 0.15}
  - {center: [1.173, -0.852], radius: 0.15}
  - {center: [1.379, -0.448], radius: 0.15}
