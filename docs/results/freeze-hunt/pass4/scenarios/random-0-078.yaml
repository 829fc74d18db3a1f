# amco eval scenarios --random 100 --seed 0: course 78 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-078
description: random course 78 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.95, -4.83, 4.83]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [9.95, 2.2]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [2.41, 5.89, -1.27, 1.05]
  name: bed0-asphalt-looks-concrete
  look: concrete
- material: rocks
  rect: [3.02, 7.07, -4.6, 3.95]
  name: bed1-rocks
- material: sand
  rect: [3.02, 7.07, -4.13, -3.07]
  name: path1-sand
- material: sand
  rect: [3.02, 5.04, -3.79, -2.72]
  name: path1-sand-corner
- material: dirt
  rect: [2.06, 5.7, -2.49, 3.18]
  name: bed2-dirt
- material: gravel
  rect: [2.06, 5.7, 1.82, 2.46]
  name: path2-gravel
obstacles:
- kind: tree
  at: [3.49, 0.08]
- kind: bush
  at: [1.07, -2.39]
lighting:
  profile:
  - [5.08, 525.91]
  - [9.38, 20.7]
