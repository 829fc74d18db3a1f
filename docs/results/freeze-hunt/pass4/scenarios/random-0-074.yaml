# amco eval scenarios --random 100 --seed 0: course 74 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-074
description: random course 74 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.61, -3.05, 3.05]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [15.61, 0.07]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [2.37, 6.9, -2.05, 1.74]
  name: bed0-bush-looks-concrete
  look: concrete
- material: mud
  rect: [2.37, 6.9, 0.15, 0.9]
  name: path0-mud
- material: mud
  rect: [2.37, 4.64, 0.77, 1.52]
  name: path0-mud-corner
- material: mud
  rect: [10.38, 12.53, -2.83, 1.91]
  name: bed1-mud
- material: rocks
  rect: [11.08, 12.14, -2.83, 1.91]
  name: path1-rocks
obstacles:
- kind: tree
  at: [8.79, 0.03]
lighting: {lux: 10000.0}
