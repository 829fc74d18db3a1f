# amco eval scenarios --random 100 --seed 0: course 64 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-064
description: random course 64 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 17.13, -3.12, 3.12]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [14.13, -0.43]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: dirt
  rect: [9.98, 13.76, -2.62, 1.54]
  name: bed0-dirt
- material: bush
  rect: [9.98, 13.76, -2.01, -1.33]
  name: path0-bush
- material: bush
  rect: [9.98, 11.87, -0.09, 0.59]
  name: path0-bush-corner
- material: asphalt
  rect: [2.89, 6.05, 0.1, 3.03]
  name: bed1-asphalt
- material: rocks
  rect: [2.89, 6.05, 0.99, 1.62]
  name: path1-rocks
- material: rocks
  rect: [8.12, 11.24, -2.97, 2.77]
  name: bed2-rocks
- material: mud
  rect: [9.68, 10.64, -2.97, 2.77]
  name: path2-mud
- material: mud
  rect: [8.12, 9.68, -0.32, 0.64]
  name: path2-mud-corner
- material: grass
  rect: [8.54, 11.67, -1.58, 2.98]
  name: bed3-grass
obstacles:
- kind: tree
  at: [7.18, 2.39]
lighting:
  profile:
  - [10.64, 445.88]
  - [11.59, 88.06]
