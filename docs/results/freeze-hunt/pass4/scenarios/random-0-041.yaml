# amco eval scenarios --random 100 --seed 0: course 41 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-041
description: random course 41 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 13.04, -4.64, 4.64]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [10.04, 0.86]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [2.11, 6.33, -1.72, 3.91]
  name: bed0-asphalt
- material: asphalt
  rect: [5.71, 7.9, -0.23, 4.21]
  name: bed1-asphalt
- material: concrete
  rect: [6.56, 7.66, -0.23, 4.21]
  name: path1-concrete
obstacles:
- kind: bush
  at: [3.77, -4.02]
- kind: pole
  at: [7.21, -0.52]
- kind: bush
  at: [4.64, -0.6]
lighting: {lux: 10000.0}
