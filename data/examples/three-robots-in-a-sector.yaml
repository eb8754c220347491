# Three robots within a 100-degree sector around a pentagon: the decentralized test says closed,
# but the robots do not surround the object (its preconditions fail, and decentral says so);
# the object escapes on the open side.
expected_verdict: escapes
name: three robots in a 100-degree sector around a pentagon
object:
  vertices: [[1, 0], ["309/1000", "951/1000"], ["-809/1000", "588/1000"], ["-809/1000", "-588/1000"], ["309/1000", "-951/1000"]]
  reference: [0, 0]
robots:
  - {center: [2, 0], radius: 0.6}
  - {center: ["1.532", "1.286"], radius: 0.6}
  - {center: ["0.347", "1.970"], radius: 0.6}
