# amco eval scenarios --random 100 --seed 0: course 68 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-068
description: random course 68 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.68, -4.87, 4.87]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [9.68, 0.03]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: dirt
  rect: [2.94, 6.16, -4.02, 1.89]
  name: bed0-dirt-looks-grass
  look: grass
- material: bush
  rect: [2.77, 7.16, -4.0, 3.79]
  name: bed1-bush
- material: grass
  rect: [2.77, 7.16, 2.78, 3.5]
  name: path1-grass
- material: mud
  rect: [4.57, 8.76, -3.59, 3.64]
  name: bed2-mud
- material: rocks
  rect: [4.57, 8.76, -0.23, 0.75]
  name: path2-rocks
- material: rocks
  rect: [4.57, 6.67, -3.45, -2.46]
  name: path2-rocks-corner
obstacles:
- kind: boulder
  at: [7.8, -3.55]
- kind: tree
  at: [6.49, 1.63]
- kind: pole
  at: [6.89, -0.15]
lighting: {lux: 10000.0}
