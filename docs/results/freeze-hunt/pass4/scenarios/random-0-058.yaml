# amco eval scenarios --random 100 --seed 0: course 58 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-058
description: random course 58 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.36, -4.21, 4.21]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [12.36, -1.34]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [5.12, 9.71, -3.56, 2.06]
  name: bed0-bush
- material: dirt
  rect: [1.04, 4.63, -2.61, 1.4]
  name: bed1-dirt
- material: gravel
  rect: [1.04, 4.63, -2.22, -1.61]
  name: path1-gravel
- material: dirt
  rect: [2.35, 7.11, -3.98, 2.92]
  name: bed2-dirt-looks-asphalt
  look: asphalt
- material: mulch
  rect: [2.35, 7.11, -0.08, 0.82]
  name: path2-mulch
- material: mulch
  rect: [2.35, 4.73, -0.57, 0.33]
  name: path2-mulch-corner
- material: mulch
  rect: [4.55, 9.63, -3.99, -1.24]
  name: bed3-mulch
obstacles: []
lighting:
  profile:
  - [3.37, 703.59]
  - [5.33, 86.9]
