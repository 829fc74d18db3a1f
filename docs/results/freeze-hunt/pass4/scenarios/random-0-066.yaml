# amco eval scenarios --random 100 --seed 0: course 66 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-066
description: random course 66 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 11.1, -4.19, 4.19]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [8.1, -0.33]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: gravel
  rect: [1.27, 6.84, 0.57, 3.64]
  name: bed0-gravel
- material: dirt
  rect: [4.88, 5.65, 0.57, 3.64]
  name: path0-dirt
- material: dirt
  rect: [4.0, 7.88, -4.07, 4.02]
  name: bed1-dirt
- material: mud
  rect: [2.23, 7.46, -2.08, 0.9]
  name: bed2-mud
obstacles:
- kind: pole
  at: [2.23, -1.54]
- kind: pole
  at: [4.58, 0.25]
- kind: tree
  at: [2.24, -1.43]
- kind: pole
  at: [4.06, 0.09]
lighting: {lux: 10000.0}
