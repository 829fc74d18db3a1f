# amco eval scenarios --random 100 --seed 0: course 31 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-031
description: random course 31 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.06, -3.65, 3.65]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [9.06, 0.63]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [2.1, 5.36, -3.39, 1.61]
  name: bed0-asphalt
- material: bush
  rect: [3.22, 5.33, -2.39, 1.53]
  name: bed1-bush
- material: concrete
  rect: [2.81, 8.75, -0.06, 2.3]
  name: bed2-concrete
- material: mud
  rect: [5.31, 6.19, -0.06, 2.3]
  name: path2-mud
- material: mud
  rect: [2.81, 5.78, 0.18, 1.06]
  name: path2-mud-corner
obstacles:
- kind: pole
  at: [3.47, 2.86]
lighting: {lux: 10000.0}
