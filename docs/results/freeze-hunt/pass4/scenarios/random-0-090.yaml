# amco eval scenarios --random 100 --seed 0: course 90 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-090
description: random course 90 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.3, -3.68, 3.68]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [11.3, -1.05]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mulch
  rect: [2.48, 4.6, -3.28, -0.25]
  name: bed0-mulch
- material: bush
  rect: [7.62, 10.87, -3.68, 0.36]
  name: bed1-bush
- material: rocks
  rect: [7.62, 10.87, -3.32, -2.4]
  name: path1-rocks
- material: sand
  rect: [6.11, 10.95, -2.07, 3.13]
  name: bed2-sand
obstacles:
- kind: tree
  at: [1.07, 2.29]
- kind: tree
  at: [3.97, 2.36]
- kind: pole
  at: [3.73, 0.25]
lighting:
  profile:
  - [0.35, 946.48]
  - [2.87, 14.49]
