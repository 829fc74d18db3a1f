# amco eval scenarios --random 100 --seed 0: course 55 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-055
description: random course 55 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 16.08, -3.07, 3.07]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [13.08, 0.78]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mulch
  rect: [1.29, 4.68, -2.7, 2.46]
  name: bed0-mulch
- material: sand
  rect: [2.74, 3.83, -2.7, 2.46]
  name: path0-sand
- material: sand
  rect: [1.29, 2.98, 0.73, 1.82]
  name: path0-sand-corner
- material: bush
  rect: [5.83, 8.27, -2.88, 1.02]
  name: bed1-bush
obstacles: []
lighting: {lux: 10000.0}
