# amco eval scenarios --random 100 --seed 0: course 89 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-089
description: random course 89 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 17.16, -3.84, 3.84]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [14.16, 1.48]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: grass
  rect: [7.23, 13.19, -1.62, 1.51]
  name: bed0-grass
- material: rocks
  rect: [7.23, 13.19, -1.56, -0.36]
  name: path0-rocks
- material: rocks
  rect: [7.23, 10.21, -0.77, 0.43]
  name: path0-rocks-corner
- material: bush
  rect: [2.39, 5.54, -2.75, 2.06]
  name: bed1-bush-looks-dirt
  look: dirt
- material: mulch
  rect: [3.97, 4.74, -2.75, 2.06]
  name: path1-mulch
- material: mulch
  rect: [2.39, 3.96, -1.52, -0.75]
  name: path1-mulch-corner
- material: mud
  rect: [6.18, 11.93, -3.79, 3.71]
  name: bed2-mud
- material: dirt
  rect: [7.14, 8.15, -3.79, 3.71]
  name: path2-dirt
- material: dirt
  rect: [6.18, 9.06, 1.52, 2.53]
  name: path2-dirt-corner
- material: gravel
  rect: [8.58, 10.99, -2.27, 0.22]
  name: bed3-gravel
- material: bush
  rect: [9.74, 10.37, -2.27, 0.22]
  name: path3-bush
- material: grass
  rect: [1.42, 5.35, -3.72, 3.41]
  name: bed4-grass-looks-mud
  look: mud
obstacles:
- kind: tree
  at: [5.47, 0.08]
- kind: bush
  at: [11.28, -1.4]
- kind: pole
  at: [12.85, 1.3]
- kind: boulder
  at: [13.51, -0.06]
lighting:
  profile:
  - [8.53, 167.88]
  - [12.63, 20.17]
