# amco eval scenarios --random 100 --seed 0: course 4 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-004
description: random course 4 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.06, -3.46, 3.46]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [15.06, -0.31]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: gravel
  rect: [2.97, 8.06, -2.2, 3.19]
  name: bed0-gravel
- material: concrete
  rect: [4.38, 8.81, -1.33, 0.74]
  name: bed1-concrete
- material: gravel
  rect: [9.36, 14.54, -1.2, 3.12]
  name: bed2-gravel
- material: mulch
  rect: [13.17, 13.88, -1.2, 3.12]
  name: path2-mulch
- material: bush
  rect: [9.8, 13.7, -2.46, 2.02]
  name: bed3-bush
obstacles: []
lighting: {lux: 10000.0}
