# amco eval scenarios --random 100 --seed 0: course 57 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-057
description: random course 57 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.41, -4.77, 4.77]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [12.41, -0.19]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mud
  rect: [4.95, 10.47, -3.52, 2.72]
  name: bed0-mud-looks-grass
  look: grass
- material: rocks
  rect: [4.95, 10.47, 1.48, 2.36]
  name: path0-rocks
- material: dirt
  rect: [7.1, 10.46, -3.14, 3.76]
  name: bed1-dirt
obstacles:
- kind: pole
  at: [2.56, 1.32]
lighting: {lux: 10000.0}
