# amco eval scenarios --random 100 --seed 0: course 98 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-098
description: random course 98 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 13.15, -3.07, 3.07]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [10.15, -1.02]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: sand
  rect: [2.6, 8.46, -0.89, 1.86]
  name: bed0-sand-looks-dirt
  look: dirt
- material: gravel
  rect: [5.25, 6.13, -0.89, 1.86]
  name: path0-gravel
- material: mulch
  rect: [1.04, 5.64, -2.95, 1.49]
  name: bed1-mulch
- material: gravel
  rect: [4.33, 10.07, -2.13, 2.01]
  name: bed2-gravel
obstacles:
- kind: tree
  at: [8.08, 2.52]
- kind: boulder
  at: [4.52, 2.24]
- kind: boulder
  at: [3.78, -1.85]
- kind: tree
  at: [6.97, 0.42]
lighting:
  profile:
  - [0.54, 602.98]
  - [1.78, 50.08]
