# expect: many-problems.yaml:4:3: object.colour: unknown key 'colour'
object:
  vertices: [[0, 0], [1, 0], [0, 1]]
  colour: red
robots:
  - {center: [3, 0], radius: 1,5}
  - {centre: [5, 0], radius: 1}
threshold: -1
