# amco eval scenarios --random 100 --seed 0: course 86 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-086
description: random course 86 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 11.36, -4.26, 4.26]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [8.36, 1.91]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: sand
  rect: [1.16, 6.2, -1.91, 2.92]
  name: bed0-sand-looks-mulch
  look: mulch
- material: mulch
  rect: [1.86, 3.04, -1.91, 2.92]
  name: path0-mulch
- material: dirt
  rect: [1.72, 6.04, -1.55, 3.86]
  name: bed1-dirt
- material: sand
  rect: [1.72, 6.04, -0.33, 0.44]
  name: path1-sand
- material: bush
  rect: [3.53, 8.19, -1.82, 2.86]
  name: bed2-bush
- material: grass
  rect: [5.89, 7.05, -1.82, 2.86]
  name: path2-grass
obstacles:
- kind: tree
  at: [6.23, 0.08]
- kind: boulder
  at: [1.37, -2.47]
- kind: bush
  at: [1.48, 2.89]
lighting:
  profile:
  - [3.9, 347.66]
  - [7.35, 89.23]
