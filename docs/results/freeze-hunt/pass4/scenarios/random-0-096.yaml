# amco eval scenarios --random 100 --seed 0: course 96 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-096
description: random course 96 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.81, -3.72, 3.72]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [15.81, -0.02]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: rocks
  rect: [12.4, 14.89, -1.9, 3.64]
  name: bed0-rocks-looks-concrete
  look: concrete
- material: mud
  rect: [12.4, 14.89, 2.39, 3.04]
  name: path0-mud
- material: mud
  rect: [9.12, 11.42, -3.34, 1.41]
  name: bed1-mud-looks-concrete
  look: concrete
obstacles:
- kind: pole
  at: [13.48, -1.23]
- kind: tree
  at: [2.78, -1.38]
lighting:
  profile:
  - [6.86, 780.22]
  - [12.05, 68.21]
