# A robot placed 0.1 into the object: the reader accepts the file (every key and number is fine),
# but verify refuses it as invalid, and so does check (it runs verify's refusals too).
name: robot overlapping the object
expected_verdict: invalid
object:
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
robots:
  - {center: [1.4, 0], radius: 0.5}
  - {center: [-2, 0], radius: 0.5}
  - {center: [0, 2], radius: 0.5}
