# amco eval scenarios --random 100 --seed 0: course 71 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-071
description: random course 71 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 16.95, -4.42, 4.42]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [13.95, -1.28]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [5.92, 10.94, 0.11, 4.29]
  name: bed0-bush
- material: grass
  rect: [5.92, 10.94, 1.17, 1.94]
  name: path0-grass
- material: grass
  rect: [5.92, 8.43, 2.91, 3.68]
  name: path0-grass-corner
- material: gravel
  rect: [7.01, 10.8, -3.77, 4.4]
  name: bed1-gravel
- material: asphalt
  rect: [8.51, 9.57, -3.77, 4.4]
  name: path1-asphalt
obstacles:
- kind: tree
  at: [7.62, -3.98]
- kind: pole
  at: [5.58, 3.91]
lighting:
  profile:
  - [5.65, 541.33]
  - [7.72, 57.92]
