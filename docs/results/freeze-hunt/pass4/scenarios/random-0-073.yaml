# amco eval scenarios --random 100 --seed 0: course 73 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-073
description: random course 73 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.92, -3.62, 3.62]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [9.92, -0.55]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [5.68, 9.72, -3.45, -0.96]
  name: bed0-bush-looks-gravel
  look: gravel
- material: mud
  rect: [5.68, 9.72, -3.02, -2.33]
  name: path0-mud
- material: mud
  rect: [5.68, 7.7, -1.8, -1.12]
  name: path0-mud-corner
- material: sand
  rect: [2.83, 7.21, -2.86, 3.02]
  name: bed1-sand
- material: mud
  rect: [4.94, 5.8, -2.86, 3.02]
  name: path1-mud
- material: mud
  rect: [2.83, 5.02, -1.93, -1.06]
  name: path1-mud-corner
- material: grass
  rect: [3.25, 8.76, -2.04, 2.77]
  name: bed2-grass
- material: mud
  rect: [3.25, 8.76, 0.97, 1.65]
  name: path2-mud
- material: concrete
  rect: [2.57, 7.41, -0.08, 3.35]
  name: bed3-concrete-looks-dirt
  look: dirt
- material: mud
  rect: [3.66, 7.33, -3.58, 2.68]
  name: bed4-mud
obstacles:
- kind: boulder
  at: [6.24, 1.87]
- kind: tree
  at: [9.65, 2.84]
- kind: tree
  at: [2.97, 3.28]
- kind: boulder
  at: [8.13, -2.43]
lighting:
  profile:
  - [5.08, 973.06]
  - [5.75, 64.6]
