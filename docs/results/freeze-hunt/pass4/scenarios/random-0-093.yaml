# amco eval scenarios --random 100 --seed 0: course 93 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-093
description: random course 93 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.84, -4.38, 4.38]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [15.84, 1.55]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: rocks
  rect: [1.69, 4.55, -3.97, 0.13]
  name: bed0-rocks-looks-asphalt
  look: asphalt
- material: mulch
  rect: [2.69, 6.85, -2.36, 0.74]
  name: bed1-mulch
- material: sand
  rect: [2.69, 6.85, -1.25, -0.24]
  name: path1-sand
- material: mud
  rect: [11.55, 13.83, -3.38, 3.8]
  name: bed2-mud-looks-gravel
  look: gravel
- material: mulch
  rect: [9.02, 13.82, -4.0, 3.75]
  name: bed3-mulch
- material: gravel
  rect: [10.46, 11.58, -4.0, 3.75]
  name: path3-gravel
obstacles:
- kind: bush
  at: [2.8, 2.03]
lighting:
  profile:
  - [1.19, 344.31]
  - [6.05, 44.62]
