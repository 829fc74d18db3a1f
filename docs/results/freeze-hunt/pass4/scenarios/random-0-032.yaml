# amco eval scenarios --random 100 --seed 0: course 32 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-032
description: random course 32 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.09, -4.9, 4.9]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [9.09, 2.32]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [2.38, 7.87, -4.79, -2.75]
  name: bed0-bush-looks-mulch
  look: mulch
- material: gravel
  rect: [2.06, 7.97, -1.83, 3.1]
  name: bed1-gravel
- material: grass
  rect: [2.06, 7.97, 0.87, 2.05]
  name: path1-grass
- material: grass
  rect: [2.06, 5.01, -1.01, 0.18]
  name: path1-grass-corner
- material: bush
  rect: [6.88, 8.93, -4.52, 4.67]
  name: bed2-bush
- material: gravel
  rect: [7.5, 8.5, -4.52, 4.67]
  name: path2-gravel
- material: gravel
  rect: [6.88, 7.91, 0.02, 1.01]
  name: path2-gravel-corner
obstacles:
- kind: boulder
  at: [1.59, 1.83]
- kind: bush
  at: [8.09, 0.21]
- kind: bush
  at: [1.97, 0.25]
- kind: boulder
  at: [1.03, 4.31]
lighting:
  profile:
  - [2.05, 143.06]
  - [6.18, 78.02]
