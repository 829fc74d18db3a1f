# amco eval scenarios --random 100 --seed 0: course 8 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-008
description: random course 8 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 17.08, -4.55, 4.55]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [14.08, -1.59]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: concrete
  rect: [5.9, 9.82, -3.08, 3.57]
  name: bed0-concrete
- material: rocks
  rect: [8.44, 9.29, -3.08, 3.57]
  name: path0-rocks
- material: grass
  rect: [5.27, 9.05, -3.58, 3.34]
  name: bed1-grass-looks-gravel
  look: gravel
- material: sand
  rect: [6.25, 6.95, -3.58, 3.34]
  name: path1-sand
- material: sand
  rect: [5.27, 7.16, -0.27, 0.43]
  name: path1-sand-corner
- material: gravel
  rect: [2.43, 5.76, -4.26, 3.6]
  name: bed2-gravel-looks-dirt
  look: dirt
- material: concrete
  rect: [2.43, 5.76, -0.33, 0.52]
  name: path2-concrete
- material: concrete
  rect: [2.43, 4.1, -2.36, -1.51]
  name: path2-concrete-corner
- material: mulch
  rect: [11.09, 13.65, -4.03, -0.24]
  name: bed3-mulch
- material: mud
  rect: [1.6, 5.42, -2.67, 2.22]
  name: bed4-mud
obstacles:
- kind: boulder
  at: [6.73, -0.38]
- kind: tree
  at: [10.07, 2.12]
- kind: tree
  at: [8.95, 4.01]
lighting:
  profile:
  - [4.04, 857.38]
  - [13.49, 76.95]
