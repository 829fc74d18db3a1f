# amco eval scenarios --random 100 --seed 0: course 23 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-023
description: random course 23 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.09, -3.66, 3.66]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [12.09, -1.6]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mud
  rect: [1.28, 5.39, -3.16, 3.15]
  name: bed0-mud
- material: concrete
  rect: [1.28, 5.39, 0.03, 1.07]
  name: path0-concrete
- material: concrete
  rect: [1.28, 3.33, 1.21, 2.25]
  name: path0-concrete-corner
- material: bush
  rect: [3.62, 6.49, -1.14, 3.24]
  name: bed1-bush-looks-asphalt
  look: asphalt
- material: mud
  rect: [5.71, 8.73, -2.49, 2.58]
  name: bed2-mud
- material: sand
  rect: [8.44, 12.07, -3.57, 3.18]
  name: bed3-sand-looks-gravel
  look: gravel
- material: gravel
  rect: [8.44, 12.07, -1.29, -0.42]
  name: path3-gravel
- material: rocks
  rect: [4.6, 10.32, -2.07, 2.43]
  name: bed4-rocks
obstacles:
- kind: pole
  at: [1.17, -0.51]
- kind: bush
  at: [9.4, -2.14]
- kind: pole
  at: [11.56, 1.57]
lighting:
  profile:
  - [4.48, 294.52]
  - [11.48, 80.94]
