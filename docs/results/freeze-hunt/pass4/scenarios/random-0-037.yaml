# amco eval scenarios --random 100 --seed 0: course 37 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-037
description: random course 37 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.58, -3.33, 3.33]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [11.58, -0.22]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: dirt
  rect: [4.75, 8.69, -3.12, 3.06]
  name: bed0-dirt
- material: bush
  rect: [5.54, 10.84, -3.17, 1.81]
  name: bed1-bush
- material: gravel
  rect: [8.65, 9.34, -3.17, 1.81]
  name: path1-gravel
- material: gravel
  rect: [5.54, 8.19, -0.29, 0.39]
  name: path1-gravel-corner
- material: dirt
  rect: [1.36, 4.07, -1.8, 1.52]
  name: bed2-dirt
- material: concrete
  rect: [1.36, 4.07, -0.38, 0.61]
  name: path2-concrete
- material: concrete
  rect: [1.36, 2.72, -1.41, -0.42]
  name: path2-concrete-corner
- material: bush
  rect: [3.32, 8.91, -2.64, 3.17]
  name: bed3-bush-looks-grass
  look: grass
- material: sand
  rect: [6.99, 7.95, -2.64, 3.17]
  name: path3-sand
- material: concrete
  rect: [8.15, 10.18, -2.44, 0.18]
  name: bed4-concrete
obstacles:
- kind: tree
  at: [5.48, 0.24]
lighting: {lux: 10000.0}
