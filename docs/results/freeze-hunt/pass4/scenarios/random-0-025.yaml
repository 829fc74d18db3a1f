# amco eval scenarios --random 100 --seed 0: course 25 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-025
description: random course 25 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 13.69, -3.68, 3.68]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [10.69, 1.42]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: concrete
  rect: [7.42, 10.01, -3.27, 3.39]
  name: bed0-concrete
- material: mud
  rect: [5.18, 7.58, -3.6, 3.67]
  name: bed1-mud-looks-dirt
  look: dirt
- material: dirt
  rect: [5.18, 7.58, -2.88, -2.22]
  name: path1-dirt
- material: grass
  rect: [3.05, 7.07, -3.47, -0.4]
  name: bed2-grass
- material: mud
  rect: [3.14, 4.08, -3.47, -0.4]
  name: path2-mud
obstacles:
- kind: boulder
  at: [4.27, -0.63]
- kind: boulder
  at: [2.13, 2.71]
- kind: boulder
  at: [1.06, 2.16]
lighting:
  profile:
  - [1.77, 734.95]
  - [7.28, 28.44]
