# amco eval scenarios --random 100 --seed 0: course 99 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-099
description: random course 99 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 13.07, -3.14, 3.14]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [10.07, 1.56]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mulch
  rect: [3.12, 8.41, -2.99, 2.86]
  name: bed0-mulch
- material: mud
  rect: [3.12, 8.41, 0.71, 1.36]
  name: path0-mud
- material: asphalt
  rect: [5.13, 9.52, -2.74, 0.29]
  name: bed1-asphalt-looks-rocks
  look: rocks
- material: rocks
  rect: [7.05, 8.09, -2.74, 0.29]
  name: path1-rocks
- material: grass
  rect: [2.92, 6.46, -2.35, 0.87]
  name: bed2-grass
- material: rocks
  rect: [2.92, 6.46, -1.88, -0.84]
  name: path2-rocks
- material: rocks
  rect: [2.92, 4.69, -2.01, -0.97]
  name: path2-rocks-corner
- material: dirt
  rect: [2.72, 7.23, -1.59, 0.57]
  name: bed3-dirt
- material: sand
  rect: [2.72, 7.23, -0.73, 0.2]
  name: path3-sand
- material: sand
  rect: [2.72, 4.97, -0.56, 0.36]
  name: path3-sand-corner
obstacles:
- kind: bush
  at: [4.25, -0.08]
- kind: pole
  at: [1.87, 0.45]
- kind: boulder
  at: [9.31, -1.64]
lighting: {lux: 10000.0}
