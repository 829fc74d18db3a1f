# amco eval scenarios --random 100 --seed 0: course 34 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-034
description: random course 34 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 16.21, -3.74, 3.74]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [13.21, -0.66]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: concrete
  rect: [9.5, 12.27, -0.67, 3.34]
  name: bed0-concrete
- material: bush
  rect: [10.23, 11.26, -0.67, 3.34]
  name: path0-bush
- material: bush
  rect: [9.5, 10.89, 2.17, 3.2]
  name: path0-bush-corner
- material: mud
  rect: [9.3, 12.26, -3.51, 2.11]
  name: bed1-mud
- material: rocks
  rect: [9.3, 12.26, -1.09, -0.25]
  name: path1-rocks
- material: grass
  rect: [4.57, 6.99, -3.62, 3.68]
  name: bed2-grass-looks-mulch
  look: mulch
- material: sand
  rect: [4.57, 6.99, -2.04, -1.14]
  name: path2-sand
- material: grass
  rect: [4.8, 10.47, -3.29, 1.7]
  name: bed3-grass
- material: sand
  rect: [6.17, 7.08, -3.29, 1.7]
  name: path3-sand
- material: sand
  rect: [4.8, 7.64, -3.14, -2.23]
  name: path3-sand-corner
- material: bush
  rect: [5.56, 8.78, -0.32, 3.69]
  name: bed4-bush
obstacles: []
lighting:
  profile:
  - [8.89, 894.08]
  - [10.84, 28.14]
