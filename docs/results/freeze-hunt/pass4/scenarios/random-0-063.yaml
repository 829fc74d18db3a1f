# amco eval scenarios --random 100 --seed 0: course 63 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-063
description: random course 63 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.7, -4.83, 4.83]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [12.7, -1.92]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: rocks
  rect: [4.58, 10.14, -3.93, 4.24]
  name: bed0-rocks
- material: concrete
  rect: [4.58, 10.14, -2.46, -1.76]
  name: path0-concrete
- material: gravel
  rect: [7.73, 10.62, -4.31, 4.09]
  name: bed1-gravel
- material: grass
  rect: [5.23, 9.77, -4.19, 1.71]
  name: bed2-grass
- material: bush
  rect: [7.42, 8.45, -4.19, 1.71]
  name: path2-bush
- material: dirt
  rect: [3.05, 9.0, -0.21, 2.64]
  name: bed3-dirt
- material: sand
  rect: [3.4, 4.33, -0.21, 2.64]
  name: path3-sand
obstacles:
- kind: tree
  at: [12.4, 2.31]
- kind: boulder
  at: [4.08, 0.69]
- kind: bush
  at: [8.48, -0.01]
lighting:
  profile:
  - [1.88, 854.62]
  - [12.12, 32.79]
