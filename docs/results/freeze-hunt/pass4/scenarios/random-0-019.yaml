# amco eval scenarios --random 100 --seed 0: course 19 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-019
description: random course 19 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.14, -4.19, 4.19]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [9.14, -1.35]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: sand
  rect: [1.43, 3.94, -0.96, 2.68]
  name: bed0-sand
- material: mulch
  rect: [2.22, 6.44, -2.44, 2.25]
  name: bed1-mulch
- material: mulch
  rect: [3.75, 8.9, -3.16, 3.59]
  name: bed2-mulch
- material: gravel
  rect: [3.75, 8.9, -2.69, -1.86]
  name: path2-gravel
- material: mud
  rect: [1.28, 4.36, -2.9, 3.39]
  name: bed3-mud
- material: asphalt
  rect: [1.28, 4.36, 0.47, 1.64]
  name: path3-asphalt
- material: asphalt
  rect: [1.28, 2.82, -2.01, -0.84]
  name: path3-asphalt-corner
obstacles:
- kind: bush
  at: [5.93, 1.83]
- kind: tree
  at: [6.79, 3.22]
- kind: tree
  at: [5.51, -1.79]
lighting:
  profile:
  - [0.89, 117.57]
  - [8.05, 48.75]
