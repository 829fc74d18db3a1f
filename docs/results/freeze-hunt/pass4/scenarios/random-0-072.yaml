# amco eval scenarios --random 100 --seed 0: course 72 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-072
description: random course 72 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.46, -4.97, 4.97]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [9.46, 0.6]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mulch
  rect: [2.48, 5.96, -4.13, 3.93]
  name: bed0-mulch
- material: asphalt
  rect: [1.12, 5.85, -0.92, 3.47]
  name: bed1-asphalt
- material: mud
  rect: [4.44, 5.39, -0.92, 3.47]
  name: path1-mud
- material: gravel
  rect: [1.92, 5.99, -4.71, 4.65]
  name: bed2-gravel
obstacles:
- kind: pole
  at: [7.83, 1.81]
- kind: boulder
  at: [5.72, -2.97]
- kind: boulder
  at: [2.84, -3.69]
- kind: pole
  at: [7.99, -4.44]
lighting: {lux: 10000.0}
