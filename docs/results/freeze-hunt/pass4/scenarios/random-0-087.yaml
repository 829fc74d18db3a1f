# amco eval scenarios --random 100 --seed 0: course 87 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-087
description: random course 87 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.59, -3.52, 3.52]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [12.59, -1.41]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: grass
  rect: [5.89, 11.44, -3.2, 2.05]
  name: bed0-grass
- material: mulch
  rect: [2.63, 5.58, -3.0, 2.52]
  name: bed1-mulch
- material: mud
  rect: [4.44, 7.54, -0.88, 1.47]
  name: bed2-mud-looks-gravel
  look: gravel
- material: rocks
  rect: [7.99, 12.44, -2.04, 2.56]
  name: bed3-rocks
- material: concrete
  rect: [7.33, 11.74, -2.61, 2.5]
  name: bed4-concrete
- material: mulch
  rect: [7.72, 8.63, -2.61, 2.5]
  name: path4-mulch
obstacles:
- kind: boulder
  at: [5.69, 2.27]
- kind: boulder
  at: [7.54, 2.59]
- kind: tree
  at: [6.57, 2.83]
lighting:
  profile:
  - [3.76, 660.2]
  - [8.16, 37.28]
