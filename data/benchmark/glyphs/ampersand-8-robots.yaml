# Glyph '&' of DejaVu Sans (fonts-dejavu-core; Bitstream Vera / DejaVu font licence,
# which allows copying and redistribution), its TrueType outline as SVG path data in font
# units, among 8 robots placed by the rule of tools/bench/glyph_scenes.py.
version: 1
name: glyph "&" in 8 robots
expected_verdict: caged
object:
  path: "M498 803Q407 722 364.5 641.5Q322 561 322 473Q322 327 428.0 230.0Q534 133 694 133Q789 133 872.0 164.5Q955 196 1028 260ZM639 915 1147 395Q1206 484 1239.0 585.5Q1272 687 1278 801H1464Q1452 669 1400.0 540.0Q1348 411 1255 285L1534 0H1282L1139 147Q1035 58 921.0 14.5Q807 -29 676 -29Q435 -29 282.0 108.5Q129 246 129 461Q129 589 196.0 701.5Q263 814 397 913Q349 976 324.0 1038.5Q299 1101 299 1161Q299 1323 410.0 1421.5Q521 1520 705 1520Q788 1520 870.5 1502.0Q953 1484 1038 1448V1266Q951 1313 872.0 1337.5Q793 1362 725 1362Q620 1362 554.5 1306.5Q489 1251 489 1163Q489 1112 518.5 1060.5Q548 1009 639 915Z"
  reference: [707, 564]
robots:
  - {center: [1654, 752], radius: 155}
  - {center: [933, 903], radius: 155}
  - {center: [483, 1692], radius: 155}
  - {center: [131, 949], radius: 155}
  - {center: [-73, 409], radius: 155}
  - {center: [248, -123], radius: 155}
  - {center: [862, -217], radius: 155}
  - {center: [1695, -96], radius: 155}
