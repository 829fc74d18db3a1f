# amco eval scenarios --random 100 --seed 0: course 2 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-002
description: random course 2 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 11.65, -3.8, 3.8]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [8.65, 0.39]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [2.7, 5.16, -1.94, 0.72]
  name: bed0-asphalt
- material: gravel
  rect: [3.6, 4.72, -1.94, 0.72]
  name: path0-gravel
- material: gravel
  rect: [2.7, 3.93, -0.6, 0.53]
  name: path0-gravel-corner
- material: gravel
  rect: [1.85, 7.27, -2.91, 1.07]
  name: bed1-gravel
- material: dirt
  rect: [1.16, 4.18, -2.9, -0.45]
  name: bed2-dirt-looks-sand
  look: sand
- material: bush
  rect: [1.32, 7.17, -2.01, 3.63]
  name: bed3-bush
- material: dirt
  rect: [1.32, 7.17, -0.57, 0.36]
  name: path3-dirt
- material: dirt
  rect: [1.32, 4.24, 0.69, 1.63]
  name: path3-dirt-corner
- material: gravel
  rect: [2.54, 5.33, -2.18, 2.24]
  name: bed4-gravel-looks-dirt
  look: dirt
obstacles:
- kind: tree
  at: [4.3, 1.76]
- kind: boulder
  at: [3.5, -0.25]
- kind: bush
  at: [3.62, 0.04]
- kind: pole
  at: [1.94, 1.93]
lighting:
  profile:
  - [3.75, 543.36]
  - [3.97, 18.97]
