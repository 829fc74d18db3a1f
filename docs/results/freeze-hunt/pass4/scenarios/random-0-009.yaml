# amco eval scenarios --random 100 --seed 0: course 9 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-009
description: random course 9 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.54, -4.97, 4.97]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [12.54, -1.32]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mud
  rect: [1.93, 7.62, -3.16, 2.0]
  name: bed0-mud
- material: sand
  rect: [1.56, 7.51, -2.71, 4.56]
  name: bed1-sand-looks-bush
  look: bush
- material: grass
  rect: [1.56, 7.51, 3.7, 4.36]
  name: path1-grass
- material: rocks
  rect: [1.38, 7.16, -1.24, 2.89]
  name: bed2-rocks
- material: asphalt
  rect: [1.38, 7.16, 1.89, 2.72]
  name: path2-asphalt
- material: asphalt
  rect: [1.38, 4.27, 0.85, 1.68]
  name: path2-asphalt-corner
obstacles:
- kind: bush
  at: [4.24, 3.17]
- kind: tree
  at: [4.14, 2.04]
lighting:
  profile:
  - [2.35, 429.66]
  - [10.38, 35.38]
