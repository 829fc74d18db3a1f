# amco eval scenarios --random 100 --seed 0: course 69 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-069
description: random course 69 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.05, -4.67, 4.67]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [12.05, -0.97]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [6.27, 11.67, -2.84, -0.05]
  name: bed0-bush-looks-grass
  look: grass
- material: mulch
  rect: [6.74, 7.8, -2.84, -0.05]
  name: path0-mulch
- material: mulch
  rect: [6.85, 12.02, -4.47, 4.65]
  name: bed1-mulch
- material: mud
  rect: [6.92, 7.68, -4.47, 4.65]
  name: path1-mud
- material: asphalt
  rect: [5.56, 11.05, -3.8, 4.54]
  name: bed2-asphalt
- material: asphalt
  rect: [5.74, 9.36, -4.41, 4.38]
  name: bed3-asphalt
- material: rocks
  rect: [5.99, 6.71, -4.41, 4.38]
  name: path3-rocks
- material: concrete
  rect: [4.86, 9.95, -4.56, 4.6]
  name: bed4-concrete
- material: mud
  rect: [4.86, 9.95, -2.7, -1.81]
  name: path4-mud
- material: mud
  rect: [4.86, 7.41, 3.02, 3.9]
  name: path4-mud-corner
obstacles: []
lighting:
  profile:
  - [1.65, 570.47]
  - [9.57, 33.39]
