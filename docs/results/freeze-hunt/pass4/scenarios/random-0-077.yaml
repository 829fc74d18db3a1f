# amco eval scenarios --random 100 --seed 0: course 77 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-077
description: random course 77 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 13.41, -3.07, 3.07]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [10.41, -0.52]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mulch
  rect: [3.67, 8.86, -2.87, 2.17]
  name: bed0-mulch
- material: dirt
  rect: [4.67, 5.43, -2.87, 2.17]
  name: path0-dirt
- material: dirt
  rect: [3.67, 6.27, 1.33, 2.09]
  name: path0-dirt-corner
- material: mud
  rect: [1.7, 7.31, -1.88, 2.85]
  name: bed1-mud
obstacles:
- kind: pole
  at: [2.56, 1.86]
- kind: boulder
  at: [2.56, -0.64]
lighting:
  profile:
  - [6.06, 574.98]
  - [6.22, 61.25]
