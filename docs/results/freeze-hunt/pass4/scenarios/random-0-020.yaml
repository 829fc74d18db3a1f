# amco eval scenarios --random 100 --seed 0: course 20 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-020
description: random course 20 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 17.22, -3.3, 3.3]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [14.22, -1.17]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mud
  rect: [9.16, 12.82, -0.79, 2.12]
  name: bed0-mud
- material: rocks
  rect: [9.16, 12.82, 0.0, 0.95]
  name: path0-rocks
- material: asphalt
  rect: [2.58, 7.75, -0.88, 2.12]
  name: bed1-asphalt
- material: mud
  rect: [2.58, 7.75, 0.45, 1.48]
  name: path1-mud
- material: mud
  rect: [2.58, 5.16, -0.59, 0.44]
  name: path1-mud-corner
- material: gravel
  rect: [7.11, 9.26, -3.09, 2.81]
  name: bed2-gravel
- material: bush
  rect: [8.03, 8.88, -3.09, 2.81]
  name: path2-bush
- material: gravel
  rect: [1.3, 6.88, -1.69, 2.63]
  name: bed3-gravel-looks-mulch
  look: mulch
- material: sand
  rect: [1.3, 6.88, -1.32, -0.49]
  name: path3-sand
- material: sand
  rect: [1.3, 4.09, -0.51, 0.32]
  name: path3-sand-corner
obstacles:
- kind: tree
  at: [10.84, -0.18]
- kind: boulder
  at: [6.74, 0.71]
lighting:
  profile:
  - [2.52, 138.83]
  - [8.47, 75.51]
