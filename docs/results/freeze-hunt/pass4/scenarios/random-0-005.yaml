# amco eval scenarios --random 100 --seed 0: course 5 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-005
description: random course 5 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.06, -4.1, 4.1]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [11.06, -0.36]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: dirt
  rect: [5.59, 8.15, -0.54, 2.07]
  name: bed0-dirt-looks-bush
  look: bush
- material: mulch
  rect: [6.37, 7.07, -0.54, 2.07]
  name: path0-mulch
- material: bush
  rect: [5.77, 10.75, -3.73, 4.05]
  name: bed1-bush
- material: concrete
  rect: [7.39, 9.41, -1.01, 1.33]
  name: bed2-concrete
obstacles:
- kind: bush
  at: [5.67, 0.83]
- kind: tree
  at: [5.46, -0.71]
- kind: boulder
  at: [7.27, -3.04]
lighting: {lux: 10000.0}
