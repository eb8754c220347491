# Nested free regions: a robot holds the object from inside its square hole while a ring of robots
# surrounds it, so the free component at the pose (the hole's) lies inside the ring's free region.
# Caged by the hole robot. Found by the slice-area property (tests/slice_area_test.cpp), whose
# independent computation first took the ring's hole for the start's.
version: 1
name: "holed seed 77 #787467: held from inside the hole"
expected_verdict: caged
object:
  vertices: [[1.3682, 0.3392], [0.9901, 1.0032], [-0.4998, 1.318], [-1.1242, 0.8503], [-1.3511, -0.4019], [-0.0112, -1.4095], [1.0639, -0.9246]]
  holes:
    - [[0, -0.8173], [-0.8173, 0], [0, 0.8173], [0.8173, 0]]
  reference: ["67561931481/2621417210000", "676076425327/23592754890000"]
robots:
  - {center: [-4.2515, 2.6648], radius: 0.4776}
  - {center: [-4.8372, -0.1048], radius: 0.4776}
  - {center: [-3.5911, -3.3074], radius: 0.4776}
  - {center: [-1.3549, -4.6706], radius: 0.4776}
  - {center: [1.7568, -4.5257], radius: 0.4776}
  - {center: [3.9996, -2.7052], radius: 0.4776}
  - {center: [4.9457, 0.3267], radius: 0.4776}
  - {center: [3.9544, 3.1034], radius: 0.4776}
  - {center: [1.491, 4.5984], radius: 0.4776}
  - {center: [-1.958, 4.4444], radius: 0.4776}
  - {center: [0, 0], radius: 0.2114}
