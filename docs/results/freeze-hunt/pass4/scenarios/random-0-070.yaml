# amco eval scenarios --random 100 --seed 0: course 70 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-070
description: random course 70 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 17.34, -3.36, 3.36]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [14.34, 1.54]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: gravel
  rect: [1.11, 3.21, -3.36, 3.16]
  name: bed0-gravel
- material: rocks
  rect: [2.85, 4.9, -2.45, 1.25]
  name: bed1-rocks-looks-sand
  look: sand
- material: concrete
  rect: [2.85, 4.9, -0.78, 0.21]
  name: path1-concrete
obstacles:
- kind: tree
  at: [8.49, 1.57]
- kind: bush
  at: [4.93, -0.16]
- kind: tree
  at: [3.69, -1.76]
- kind: bush
  at: [7.12, 0.83]
lighting: {lux: 10000.0}
