# amco eval scenarios --random 100 --seed 0: course 62 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-062
description: random course 62 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.68, -3.19, 3.19]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [15.68, -0.29]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [9.78, 12.39, -3.01, 0.19]
  name: bed0-asphalt
- material: gravel
  rect: [5.68, 10.83, -1.25, 2.34]
  name: bed1-gravel
- material: sand
  rect: [5.68, 10.83, 0.01, 1.12]
  name: path1-sand
- material: mulch
  rect: [9.64, 15.18, -3.0, 3.19]
  name: bed2-mulch
obstacles:
- kind: tree
  at: [10.74, -2.36]
- kind: pole
  at: [14.11, -1.39]
- kind: bush
  at: [10.48, -0.15]
lighting: {lux: 10000.0}
