# amco eval scenarios --random 100 --seed 0: course 17 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-017
description: random course 17 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 13.89, -4.75, 4.75]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [10.89, 1.46]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [3.17, 8.19, -0.48, 3.91]
  name: bed0-asphalt-looks-gravel
  look: gravel
- material: rocks
  rect: [4.88, 5.92, -0.48, 3.91]
  name: path0-rocks
- material: gravel
  rect: [1.66, 5.71, -4.18, 2.5]
  name: bed1-gravel
- material: sand
  rect: [1.62, 5.04, -4.63, 0.54]
  name: bed2-sand
- material: dirt
  rect: [3.13, 8.72, -2.12, 2.54]
  name: bed3-dirt
- material: mud
  rect: [3.13, 8.72, -1.85, -0.74]
  name: path3-mud
- material: mud
  rect: [3.13, 5.92, 1.21, 2.32]
  name: path3-mud-corner
obstacles:
- kind: tree
  at: [4.31, -0.35]
lighting:
  profile:
  - [0.83, 689.17]
  - [1.55, 29.21]
