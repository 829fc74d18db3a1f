# amco eval scenarios --random 100 --seed 0: course 36 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-036
description: random course 36 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 16.25, -4.07, 4.07]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [13.25, -1.68]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: grass
  rect: [5.81, 8.36, -2.73, 3.88]
  name: bed0-grass
- material: dirt
  rect: [4.62, 8.15, -4.06, -0.37]
  name: bed1-dirt
- material: bush
  rect: [4.62, 8.15, -3.06, -1.95]
  name: path1-bush
- material: bush
  rect: [4.62, 6.39, -2.09, -0.98]
  name: path1-bush-corner
- material: rocks
  rect: [6.46, 12.24, 0.35, 3.12]
  name: bed2-rocks-looks-bush
  look: bush
- material: mud
  rect: [9.09, 10.03, 0.35, 3.12]
  name: path2-mud
- material: sand
  rect: [2.59, 8.46, -2.54, 1.8]
  name: bed3-sand
- material: dirt
  rect: [4.96, 6.06, -2.54, 1.8]
  name: path3-dirt
obstacles:
- kind: pole
  at: [8.39, 3.43]
- kind: tree
  at: [12.22, 2.13]
lighting: {lux: 10000.0}
