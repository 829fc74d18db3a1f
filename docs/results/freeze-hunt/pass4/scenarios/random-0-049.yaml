# amco eval scenarios --random 100 --seed 0: course 49 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-049
description: random course 49 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.77, -4.23, 4.23]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [11.77, 1.81]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: dirt
  rect: [2.78, 8.35, -4.19, -0.81]
  name: bed0-dirt
- material: mulch
  rect: [6.5, 10.48, -2.64, 2.1]
  name: bed1-mulch
- material: mud
  rect: [6.5, 10.48, -0.85, 0.02]
  name: path1-mud
- material: dirt
  rect: [1.28, 7.26, -1.17, 4.03]
  name: bed2-dirt
- material: concrete
  rect: [1.28, 7.26, -0.53, 0.53]
  name: path2-concrete
obstacles:
- kind: tree
  at: [3.16, 3.47]
- kind: boulder
  at: [10.16, 0.46]
lighting: {lux: 10000.0}
