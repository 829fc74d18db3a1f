# amco eval scenarios --random 100 --seed 0: course 29 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-029
description: random course 29 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 11.03, -3.96, 3.96]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [8.03, -1.27]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: rocks
  rect: [2.17, 5.77, 1.41, 3.55]
  name: bed0-rocks
- material: dirt
  rect: [2.17, 5.77, 1.43, 2.21]
  name: path0-dirt
- material: dirt
  rect: [2.17, 3.97, 2.25, 3.03]
  name: path0-dirt-corner
- material: sand
  rect: [3.4, 7.86, -0.72, 2.34]
  name: bed1-sand-looks-grass
  look: grass
- material: mud
  rect: [4.72, 7.4, -2.82, -0.35]
  name: bed2-mud-looks-bush
  look: bush
- material: bush
  rect: [5.03, 5.73, -2.82, -0.35]
  name: path2-bush
- material: bush
  rect: [4.72, 6.06, -1.53, -0.83]
  name: path2-bush-corner
- material: bush
  rect: [3.56, 7.22, -2.44, -0.03]
  name: bed3-bush
- material: asphalt
  rect: [2.94, 7.01, -3.92, 3.95]
  name: bed4-asphalt
- material: mud
  rect: [4.84, 5.68, -3.92, 3.95]
  name: path4-mud
- material: mud
  rect: [2.94, 4.98, 2.69, 3.53]
  name: path4-mud-corner
obstacles: []
lighting:
  profile:
  - [3.56, 858.28]
  - [4.09, 71.06]
