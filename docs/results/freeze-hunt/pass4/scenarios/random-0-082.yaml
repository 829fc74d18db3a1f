# amco eval scenarios --random 100 --seed 0: course 82 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-082
description: random course 82 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 13.08, -3.18, 3.18]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [10.08, -0.47]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [6.99, 9.71, -1.56, 2.69]
  name: bed0-bush
- material: asphalt
  rect: [4.09, 8.32, -1.59, 1.59]
  name: bed1-asphalt
- material: mulch
  rect: [3.71, 7.6, -1.98, 0.53]
  name: bed2-mulch
- material: sand
  rect: [6.95, 9.46, -3.1, 3.05]
  name: bed3-sand
- material: mud
  rect: [8.6, 9.25, -3.1, 3.05]
  name: path3-mud
- material: mud
  rect: [6.95, 8.21, -2.65, -2.0]
  name: path3-mud-corner
- material: rocks
  rect: [5.09, 9.22, -1.08, 3.11]
  name: bed4-rocks-looks-gravel
  look: gravel
- material: mulch
  rect: [5.16, 6.23, -1.08, 3.11]
  name: path4-mulch
obstacles:
- kind: boulder
  at: [4.05, -0.37]
- kind: pole
  at: [8.4, -1.84]
- kind: boulder
  at: [5.97, 0.31]
- kind: tree
  at: [9.67, 2.05]
lighting: {lux: 10000.0}
