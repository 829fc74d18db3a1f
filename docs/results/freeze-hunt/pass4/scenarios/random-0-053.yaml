# amco eval scenarios --random 100 --seed 0: course 53 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-053
description: random course 53 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 11.14, -3.42, 3.42]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [8.14, 1.4]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mud
  rect: [2.17, 6.11, 0.43, 3.18]
  name: bed0-mud
- material: grass
  rect: [3.92, 7.65, -2.87, 0.22]
  name: bed1-grass
- material: asphalt
  rect: [1.73, 6.59, -3.41, 2.18]
  name: bed2-asphalt
- material: concrete
  rect: [1.73, 6.59, -1.35, -0.52]
  name: path2-concrete
obstacles:
- kind: bush
  at: [5.89, 2.9]
- kind: boulder
  at: [2.79, 2.79]
lighting:
  profile:
  - [6.1, 118.41]
  - [6.66, 55.14]
