# amco eval scenarios --random 100 --seed 0: course 6 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-006
description: random course 6 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.3, -3.43, 3.43]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [11.3, 0.78]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mulch
  rect: [4.86, 9.0, -3.37, 2.64]
  name: bed0-mulch-looks-gravel
  look: gravel
- material: concrete
  rect: [4.97, 5.92, -3.37, 2.64]
  name: path0-concrete
- material: dirt
  rect: [2.62, 8.15, -2.1, 0.22]
  name: bed1-dirt
- material: concrete
  rect: [1.09, 6.33, -1.2, 3.23]
  name: bed2-concrete
- material: mulch
  rect: [3.49, 7.61, -3.21, 3.42]
  name: bed3-mulch
- material: rocks
  rect: [4.2, 5.15, -3.21, 3.42]
  name: path3-rocks
obstacles: []
lighting:
  profile:
  - [6.89, 125.25]
  - [11.29, 32.76]
