# amco eval scenarios --random 100 --seed 0: course 44 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-044
description: random course 44 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 17.45, -4.37, 4.37]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [14.45, -0.17]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: gravel
  rect: [1.4, 3.53, -4.28, 2.43]
  name: bed0-gravel-looks-grass
  look: grass
- material: bush
  rect: [4.26, 7.19, -3.87, -1.71]
  name: bed1-bush
- material: concrete
  rect: [6.41, 10.49, -2.33, 3.66]
  name: bed2-concrete
- material: gravel
  rect: [6.41, 10.49, -1.01, -0.15]
  name: path2-gravel
- material: gravel
  rect: [6.41, 8.45, -0.8, 0.06]
  name: path2-gravel-corner
- material: sand
  rect: [10.02, 14.14, -3.07, 0.32]
  name: bed3-sand
obstacles:
- kind: bush
  at: [11.1, 0.53]
- kind: bush
  at: [5.23, -2.23]
lighting: {lux: 10000.0}
