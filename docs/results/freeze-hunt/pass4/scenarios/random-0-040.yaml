# amco eval scenarios --random 100 --seed 0: course 40 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-040
description: random course 40 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 16.11, -4.18, 4.18]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [13.11, -1.88]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: dirt
  rect: [7.69, 12.52, -3.55, 2.73]
  name: bed0-dirt
- material: mud
  rect: [7.69, 12.52, -1.99, -0.92]
  name: path0-mud
- material: mud
  rect: [7.69, 10.11, 0.66, 1.73]
  name: path0-mud-corner
- material: sand
  rect: [1.59, 6.51, -4.0, 3.92]
  name: bed1-sand-looks-asphalt
  look: asphalt
obstacles:
- kind: tree
  at: [6.95, -1.0]
- kind: tree
  at: [9.16, -3.09]
- kind: tree
  at: [7.66, 2.05]
lighting:
  profile:
  - [4.41, 307.52]
  - [11.91, 52.28]
