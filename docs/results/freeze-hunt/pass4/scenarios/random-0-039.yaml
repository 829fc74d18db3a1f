# amco eval scenarios --random 100 --seed 0: course 39 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-039
description: random course 39 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 17.0, -3.64, 3.64]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [14.0, 0.59]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: rocks
  rect: [6.62, 12.4, -2.59, 0.09]
  name: bed0-rocks
- material: bush
  rect: [3.86, 7.42, -1.37, 3.42]
  name: bed1-bush
obstacles: []
lighting:
  profile:
  - [1.25, 482.26]
  - [13.59, 51.26]
