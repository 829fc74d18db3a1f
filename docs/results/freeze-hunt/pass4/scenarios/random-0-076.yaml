# amco eval scenarios --random 100 --seed 0: course 76 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-076
description: random course 76 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.95, -3.18, 3.18]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [9.95, 0.77]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: sand
  rect: [2.12, 5.98, -3.07, 0.37]
  name: bed0-sand
- material: gravel
  rect: [3.71, 6.65, -2.66, 1.98]
  name: bed1-gravel
obstacles:
- kind: pole
  at: [2.51, -2.27]
- kind: boulder
  at: [2.17, -1.37]
- kind: pole
  at: [3.39, -0.35]
lighting:
  profile:
  - [1.45, 227.6]
  - [5.76, 77.03]
