# amco eval scenarios --random 100 --seed 0: course 12 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-012
description: random course 12 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.39, -4.26, 4.26]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [11.39, -0.9]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: sand
  rect: [7.41, 11.13, -4.22, 3.75]
  name: bed0-sand
- material: grass
  rect: [1.82, 4.82, -1.29, 3.57]
  name: bed1-grass-looks-concrete
  look: concrete
- material: asphalt
  rect: [1.82, 4.82, 0.9, 1.99]
  name: path1-asphalt
- material: grass
  rect: [6.42, 10.58, -3.87, 1.18]
  name: bed2-grass
- material: gravel
  rect: [5.27, 9.23, -4.24, 4.25]
  name: bed3-gravel
- material: grass
  rect: [2.69, 8.14, -3.97, 4.11]
  name: bed4-grass
obstacles:
- kind: tree
  at: [7.84, -3.22]
- kind: bush
  at: [1.65, -0.13]
lighting:
  profile:
  - [1.57, 342.81]
  - [5.09, 20.44]
