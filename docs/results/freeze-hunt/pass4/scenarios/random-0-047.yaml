# amco eval scenarios --random 100 --seed 0: course 47 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-047
description: random course 47 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.67, -3.86, 3.86]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [12.67, 1.83]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: sand
  rect: [9.96, 12.2, -0.03, 2.65]
  name: bed0-sand
- material: bush
  rect: [5.93, 10.58, -3.46, 1.4]
  name: bed1-bush
- material: gravel
  rect: [2.56, 6.81, -3.32, 2.12]
  name: bed2-gravel
- material: mud
  rect: [2.56, 6.81, 0.52, 1.7]
  name: path2-mud
- material: mud
  rect: [8.18, 10.42, -3.77, 2.46]
  name: bed3-mud
obstacles:
- kind: bush
  at: [3.05, -2.65]
- kind: tree
  at: [5.57, -3.53]
- kind: tree
  at: [11.45, -0.65]
lighting: {lux: 10000.0}
