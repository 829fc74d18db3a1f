# amco eval scenarios --random 100 --seed 0: course 83 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-083
description: random course 83 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.99, -3.46, 3.46]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [11.99, -0.02]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: gravel
  rect: [3.92, 8.1, -1.67, 0.79]
  name: bed0-gravel
- material: grass
  rect: [3.92, 8.1, -0.94, 0.15]
  name: path0-grass
- material: mud
  rect: [3.25, 9.12, -2.96, 3.21]
  name: bed1-mud-looks-rocks
  look: rocks
- material: mud
  rect: [5.58, 11.02, 0.04, 2.67]
  name: bed2-mud-looks-concrete
  look: concrete
- material: rocks
  rect: [5.96, 8.04, -1.71, 1.16]
  name: bed3-rocks
- material: asphalt
  rect: [1.6, 6.55, -1.58, 2.99]
  name: bed4-asphalt
- material: grass
  rect: [1.6, 6.55, -1.18, -0.18]
  name: path4-grass
obstacles:
- kind: pole
  at: [4.06, -2.06]
- kind: boulder
  at: [5.22, 0.95]
- kind: boulder
  at: [9.21, -0.73]
- kind: tree
  at: [6.69, -2.44]
lighting:
  profile:
  - [2.05, 966.04]
  - [8.86, 66.9]
