# amco eval scenarios --random 100 --seed 0: course 81 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-081
description: random course 81 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.1, -3.98, 3.98]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [15.1, -1.05]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [3.45, 8.14, -2.83, 3.47]
  name: bed0-asphalt-looks-bush
  look: bush
- material: rocks
  rect: [3.45, 8.14, 0.22, 1.12]
  name: path0-rocks
- material: mulch
  rect: [4.13, 9.93, -1.81, 2.22]
  name: bed1-mulch-looks-dirt
  look: dirt
- material: rocks
  rect: [4.13, 9.93, 1.34, 2.11]
  name: path1-rocks
- material: rocks
  rect: [4.13, 7.03, -1.75, -0.97]
  name: path1-rocks-corner
obstacles:
- kind: tree
  at: [8.22, -3.23]
- kind: pole
  at: [9.72, -0.82]
- kind: pole
  at: [5.1, -3.51]
lighting:
  profile:
  - [2.69, 144.56]
  - [11.29, 19.54]
