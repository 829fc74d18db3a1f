# amco eval scenarios --random 100 --seed 0: course 35 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-035
description: random course 35 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.08, -4.15, 4.15]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [9.08, 0.49]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [2.66, 7.19, -1.1, 3.66]
  name: bed0-asphalt
- material: bush
  rect: [2.66, 7.19, 2.03, 2.8]
  name: path0-bush
- material: sand
  rect: [3.31, 6.71, -4.14, 4.13]
  name: bed1-sand-looks-asphalt
  look: asphalt
- material: asphalt
  rect: [3.31, 6.71, -3.9, -3.05]
  name: path1-asphalt
- material: asphalt
  rect: [3.31, 5.01, 0.19, 1.04]
  name: path1-asphalt-corner
- material: concrete
  rect: [2.67, 6.06, -4.08, 2.73]
  name: bed2-concrete
- material: rocks
  rect: [4.62, 5.36, -4.08, 2.73]
  name: path2-rocks
- material: rocks
  rect: [2.67, 4.37, -2.5, -1.76]
  name: path2-rocks-corner
- material: gravel
  rect: [1.44, 5.6, -3.78, 4.01]
  name: bed3-gravel-looks-sand
  look: sand
- material: bush
  rect: [2.37, 3.19, -3.78, 4.01]
  name: path3-bush
- material: rocks
  rect: [1.94, 7.39, -1.99, 3.83]
  name: bed4-rocks
- material: dirt
  rect: [4.2, 5.26, -1.99, 3.83]
  name: path4-dirt
- material: dirt
  rect: [1.94, 4.67, 0.42, 1.48]
  name: path4-dirt-corner
obstacles: []
lighting:
  profile:
  - [0.86, 520.69]
  - [9.08, 85.04]
