# amco eval scenarios --random 100 --seed 0: course 59 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-059
description: random course 59 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.85, -4.68, 4.68]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [9.85, 1.3]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: sand
  rect: [1.08, 5.89, -4.33, 1.71]
  name: bed0-sand-looks-concrete
  look: concrete
- material: mud
  rect: [1.24, 3.39, -4.17, 2.83]
  name: bed1-mud
- material: rocks
  rect: [1.73, 2.8, -4.17, 2.83]
  name: path1-rocks
obstacles:
- kind: bush
  at: [1.43, -1.53]
lighting:
  profile:
  - [0.11, 316.53]
  - [5.67, 88.04]
