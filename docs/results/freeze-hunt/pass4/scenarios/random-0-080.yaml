# amco eval scenarios --random 100 --seed 0: course 80 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-080
description: random course 80 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 16.7, -3.22, 3.22]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [13.7, 1.48]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: sand
  rect: [4.87, 7.82, -2.17, 2.69]
  name: bed0-sand
- material: concrete
  rect: [3.06, 8.92, -2.82, 3.02]
  name: bed1-concrete
- material: mulch
  rect: [5.18, 5.87, -2.82, 3.02]
  name: path1-mulch
- material: mulch
  rect: [3.06, 5.99, -2.16, -1.47]
  name: path1-mulch-corner
obstacles:
- kind: pole
  at: [12.93, 0.01]
- kind: boulder
  at: [3.7, 1.77]
- kind: tree
  at: [1.38, -2.54]
lighting: {lux: 10000.0}
