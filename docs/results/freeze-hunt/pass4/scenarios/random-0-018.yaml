# amco eval scenarios --random 100 --seed 0: course 18 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-018
description: random course 18 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.2, -3.4, 3.4]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [15.2, -0.19]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: sand
  rect: [5.47, 9.09, -3.23, 1.52]
  name: bed0-sand-looks-asphalt
  look: asphalt
- material: sand
  rect: [6.14, 8.5, -3.37, 2.06]
  name: bed1-sand
- material: rocks
  rect: [1.49, 4.17, -2.64, -0.11]
  name: bed2-rocks
- material: gravel
  rect: [2.11, 3.11, -2.64, -0.11]
  name: path2-gravel
obstacles:
- kind: tree
  at: [1.4, -1.51]
- kind: tree
  at: [2.02, 2.31]
- kind: tree
  at: [11.24, -2.61]
- kind: tree
  at: [7.69, -2.47]
lighting:
  profile:
  - [6.69, 216.13]
  - [7.97, 31.13]
