# amco eval scenarios --random 100 --seed 0: course 21 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-021
description: random course 21 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.26, -4.89, 4.89]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [11.26, -1.76]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mud
  rect: [4.77, 9.27, -3.24, 0.37]
  name: bed0-mud
- material: rocks
  rect: [5.95, 7.1, -3.24, 0.37]
  name: path0-rocks
- material: rocks
  rect: [4.77, 7.02, -0.95, 0.2]
  name: path0-rocks-corner
- material: asphalt
  rect: [2.3, 6.35, -4.22, 3.16]
  name: bed1-asphalt
- material: bush
  rect: [4.9, 5.71, -4.22, 3.16]
  name: path1-bush
- material: asphalt
  rect: [2.31, 7.91, -2.84, 2.96]
  name: bed2-asphalt
- material: concrete
  rect: [2.31, 7.91, 0.86, 1.64]
  name: path2-concrete
- material: concrete
  rect: [2.31, 5.11, -2.33, -1.56]
  name: path2-concrete-corner
obstacles:
- kind: boulder
  at: [9.93, 3.14]
- kind: tree
  at: [3.0, -2.24]
- kind: boulder
  at: [7.58, -1.04]
lighting: {lux: 10000.0}
