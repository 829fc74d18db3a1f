# amco eval scenarios --random 100 --seed 0: course 65 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-065
description: random course 65 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.55, -3.14, 3.14]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [9.55, 0.52]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mulch
  rect: [1.95, 7.47, -2.59, 1.32]
  name: bed0-mulch
- material: bush
  rect: [5.91, 9.13, 0.14, 3.12]
  name: bed1-bush-looks-mud
  look: mud
- material: concrete
  rect: [2.86, 8.66, -2.23, 3.04]
  name: bed2-concrete
- material: mud
  rect: [5.25, 5.98, -2.23, 3.04]
  name: path2-mud
- material: asphalt
  rect: [1.33, 6.94, -1.55, 2.28]
  name: bed3-asphalt-looks-concrete
  look: concrete
obstacles: []
lighting:
  profile:
  - [6.88, 297.74]
  - [9.32, 66.73]
