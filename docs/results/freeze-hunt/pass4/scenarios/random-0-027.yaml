# amco eval scenarios --random 100 --seed 0: course 27 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-027
description: random course 27 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 17.18, -4.07, 4.07]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [14.18, -1.22]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [5.95, 10.7, -3.17, 4.0]
  name: bed0-bush
- material: concrete
  rect: [9.57, 13.95, -3.96, 3.37]
  name: bed1-concrete-looks-mud
  look: mud
- material: mulch
  rect: [9.57, 13.95, -0.16, 0.77]
  name: path1-mulch
- material: sand
  rect: [7.79, 12.59, -2.03, 2.97]
  name: bed2-sand
- material: rocks
  rect: [11.24, 12.42, -2.03, 2.97]
  name: path2-rocks
- material: mud
  rect: [6.21, 11.8, -3.94, 3.78]
  name: bed3-mud-looks-bush
  look: bush
- material: bush
  rect: [9.57, 12.06, -2.79, -0.24]
  name: bed4-bush
obstacles:
- kind: bush
  at: [14.09, -2.84]
lighting:
  profile:
  - [9.23, 325.98]
  - [9.26, 44.99]
