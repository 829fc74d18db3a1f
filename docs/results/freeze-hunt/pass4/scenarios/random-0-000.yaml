# amco eval scenarios --random 100 --seed 0: course 0 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-000
description: random course 0 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 16.1, -3.54, 3.54]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [13.1, -1.62]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: concrete
  rect: [7.25, 12.5, -2.08, 3.0]
  name: bed0-concrete
- material: rocks
  rect: [1.02, 6.28, -3.52, 2.84]
  name: bed1-rocks-looks-mud
  look: mud
obstacles: []
lighting: {lux: 10000.0}
