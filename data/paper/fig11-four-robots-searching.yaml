# Wang & Kumar, Fig. 11 (stage IV): four robots trap the object only at its current orientation.
# The paper gives no coordinates. Same six-lobed star as in fig10-twenty-robots.yaml; four robots
# of radius 0.6 at distance 2.1 from its centre, clear of it at every orientation. At theta = 0
# the lobes block the gaps (the slice is bounded); turned by 5 to 25 degrees the slices are
# unbounded, and the star escapes (`cagecheck verify`): the robots must search for closure.
name: paper fig. 11, four robots trapping the current orientation only (stage IV)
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
  - {center: [2.083, 0.263], radius: 0.6}
  - {center: [-0.263, 2.083], radius: 0.6}
  - {center: [-2.083, -0.263], radius: 0.6}
  - {center: [0.263, -2.083], radius: 0.6}
