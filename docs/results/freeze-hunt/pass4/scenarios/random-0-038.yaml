# amco eval scenarios --random 100 --seed 0: course 38 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-038
description: random course 38 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 11.16, -3.07, 3.07]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [8.16, 0.1]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: rocks
  rect: [2.12, 7.75, -2.71, 1.99]
  name: bed0-rocks
- material: bush
  rect: [1.78, 7.66, -0.65, 1.65]
  name: bed1-bush
- material: concrete
  rect: [5.77, 6.67, -0.65, 1.65]
  name: path1-concrete
- material: mud
  rect: [2.76, 6.22, -1.97, 1.67]
  name: bed2-mud-looks-bush
  look: bush
obstacles:
- kind: boulder
  at: [4.41, -1.05]
- kind: tree
  at: [6.29, -2.17]
- kind: pole
  at: [6.52, 1.68]
lighting: {lux: 10000.0}
