# amco eval scenarios --random 100 --seed 0: course 33 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-033
description: random course 33 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.51, -4.15, 4.15]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [11.51, 0.04]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mulch
  rect: [6.54, 11.01, -2.16, 3.8]
  name: bed0-mulch
- material: mud
  rect: [6.18, 11.03, -1.88, 0.91]
  name: bed1-mud-looks-gravel
  look: gravel
- material: rocks
  rect: [3.52, 7.99, -3.18, 0.46]
  name: bed2-rocks-looks-asphalt
  look: asphalt
- material: dirt
  rect: [5.27, 6.08, -3.18, 0.46]
  name: path2-dirt
- material: mulch
  rect: [6.38, 9.12, -4.09, 3.2]
  name: bed3-mulch
- material: grass
  rect: [6.08, 10.29, -2.84, 3.36]
  name: bed4-grass-looks-concrete
  look: concrete
obstacles: []
lighting:
  profile:
  - [8.02, 137.37]
  - [11.42, 55.69]
