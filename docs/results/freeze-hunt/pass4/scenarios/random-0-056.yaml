# amco eval scenarios --random 100 --seed 0: course 56 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-056
description: random course 56 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.79, -4.01, 4.01]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [12.79, -2.0]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mulch
  rect: [2.47, 5.58, -3.42, -0.08]
  name: bed0-mulch
- material: asphalt
  rect: [4.97, 10.7, -1.33, 0.99]
  name: bed1-asphalt
- material: dirt
  rect: [3.42, 8.34, 0.39, 3.36]
  name: bed2-dirt
- material: mulch
  rect: [6.31, 7.2, 0.39, 3.36]
  name: path2-mulch
- material: mulch
  rect: [3.42, 5.88, 1.07, 1.95]
  name: path2-mulch-corner
- material: mud
  rect: [1.26, 4.32, -1.12, 3.05]
  name: bed3-mud
- material: rocks
  rect: [3.3, 4.19, -1.12, 3.05]
  name: path3-rocks
obstacles:
- kind: pole
  at: [9.99, 2.98]
lighting:
  profile:
  - [5.61, 384.24]
  - [7.07, 75.03]
