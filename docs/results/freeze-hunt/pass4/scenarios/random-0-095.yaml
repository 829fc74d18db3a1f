# amco eval scenarios --random 100 --seed 0: course 95 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-095
description: random course 95 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.01, -3.8, 3.8]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [15.01, -1.05]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mud
  rect: [4.07, 7.62, -0.58, 3.42]
  name: bed0-mud
- material: gravel
  rect: [6.28, 11.61, -3.36, 3.59]
  name: bed1-gravel-looks-rocks
  look: rocks
- material: concrete
  rect: [6.59, 8.87, -3.07, 3.61]
  name: bed2-concrete
obstacles:
- kind: tree
  at: [1.25, -0.21]
- kind: pole
  at: [6.0, -2.35]
- kind: pole
  at: [2.74, -2.91]
- kind: tree
  at: [5.2, 3.17]
lighting:
  profile:
  - [3.76, 435.23]
  - [6.5, 65.01]
