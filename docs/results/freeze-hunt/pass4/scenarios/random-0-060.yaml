# amco eval scenarios --random 100 --seed 0: course 60 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-060
description: random course 60 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.99, -4.89, 4.89]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [15.99, 0.82]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: concrete
  rect: [6.27, 11.16, 0.19, 2.46]
  name: bed0-concrete
- material: rocks
  rect: [8.4, 9.53, 0.19, 2.46]
  name: path0-rocks
- material: rocks
  rect: [6.27, 8.71, 0.4, 1.52]
  name: path0-rocks-corner
- material: mud
  rect: [1.78, 5.23, -1.56, 2.77]
  name: bed1-mud
- material: mulch
  rect: [1.78, 5.23, -0.69, 0.23]
  name: path1-mulch
- material: mulch
  rect: [2.43, 6.4, -3.72, 0.95]
  name: bed2-mulch-looks-sand
  look: sand
- material: rocks
  rect: [5.25, 6.21, -3.72, 0.95]
  name: path2-rocks
- material: rocks
  rect: [2.43, 4.41, -0.65, 0.31]
  name: path2-rocks-corner
obstacles:
- kind: tree
  at: [10.07, -0.78]
- kind: boulder
  at: [14.0, -3.41]
- kind: bush
  at: [8.06, 1.13]
lighting: {lux: 10000.0}
