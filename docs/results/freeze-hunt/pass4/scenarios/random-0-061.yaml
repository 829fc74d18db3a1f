# amco eval scenarios --random 100 --seed 0: course 61 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-061
description: random course 61 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.19, -4.07, 4.07]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [11.19, 0.32]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: concrete
  rect: [4.89, 9.21, -3.2, -0.57]
  name: bed0-concrete
- material: bush
  rect: [4.88, 9.58, -3.83, 2.09]
  name: bed1-bush
- material: concrete
  rect: [5.56, 6.7, -3.83, 2.09]
  name: path1-concrete
- material: concrete
  rect: [4.88, 7.23, -0.17, 0.97]
  name: path1-concrete-corner
- material: concrete
  rect: [6.55, 10.07, -3.82, 3.2]
  name: bed2-concrete
- material: mulch
  rect: [1.45, 3.79, -3.53, 2.2]
  name: bed3-mulch
obstacles:
- kind: pole
  at: [4.67, 3.14]
- kind: pole
  at: [2.21, -2.42]
- kind: boulder
  at: [9.54, -2.03]
lighting:
  profile:
  - [0.82, 114.99]
  - [5.8, 96.46]
