# amco eval scenarios --random 100 --seed 0: course 97 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-097
description: random course 97 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 16.44, -3.49, 3.49]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [13.44, -1.58]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mud
  rect: [2.18, 6.07, -2.84, 0.04]
  name: bed0-mud
- material: mulch
  rect: [1.66, 5.03, -2.87, -0.59]
  name: bed1-mulch
- material: mulch
  rect: [4.35, 10.09, -1.67, 2.89]
  name: bed2-mulch-looks-asphalt
  look: asphalt
- material: bush
  rect: [4.35, 10.09, -1.55, -0.61]
  name: path2-bush
- material: asphalt
  rect: [4.22, 7.39, -3.44, -1.02]
  name: bed3-asphalt
obstacles:
- kind: pole
  at: [2.37, -2.41]
lighting:
  profile:
  - [0.17, 783.92]
  - [7.49, 71.18]
