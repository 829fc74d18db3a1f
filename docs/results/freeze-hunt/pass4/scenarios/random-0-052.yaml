# amco eval scenarios --random 100 --seed 0: course 52 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-052
description: random course 52 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.9, -3.4, 3.4]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [12.9, -0.53]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: rocks
  rect: [2.34, 5.05, -0.63, 2.68]
  name: bed0-rocks-looks-concrete
  look: concrete
- material: sand
  rect: [1.63, 3.75, -2.15, 0.01]
  name: bed1-sand-looks-grass
  look: grass
- material: sand
  rect: [4.4, 10.15, -3.37, -0.43]
  name: bed2-sand
- material: mulch
  rect: [5.75, 6.88, -3.37, -0.43]
  name: path2-mulch
- material: mud
  rect: [1.71, 5.34, -1.02, 1.39]
  name: bed3-mud
- material: sand
  rect: [1.99, 2.97, -1.02, 1.39]
  name: path3-sand
- material: sand
  rect: [1.71, 3.52, -0.25, 0.74]
  name: path3-sand-corner
- material: concrete
  rect: [2.36, 5.48, -3.13, 2.12]
  name: bed4-concrete
- material: asphalt
  rect: [3.29, 4.48, -3.13, 2.12]
  name: path4-asphalt
- material: asphalt
  rect: [2.36, 3.92, 0.71, 1.9]
  name: path4-asphalt-corner
obstacles: []
lighting:
  profile:
  - [11.22, 402.25]
  - [11.54, 82.89]
