# amco eval scenarios --random 100 --seed 0: course 45 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-045
description: random course 45 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 13.19, -3.21, 3.21]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [10.19, -1.44]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: gravel
  rect: [7.55, 9.81, -1.97, 1.99]
  name: bed0-gravel
- material: mulch
  rect: [2.64, 8.47, -2.17, 1.64]
  name: bed1-mulch-looks-gravel
  look: gravel
obstacles: []
lighting: {lux: 10000.0}
