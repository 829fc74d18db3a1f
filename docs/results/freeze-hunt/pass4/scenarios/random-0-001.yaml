# amco eval scenarios --random 100 --seed 0: course 1 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-001
description: random course 1 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.12, -4.11, 4.11]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [15.12, 1.24]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [3.81, 6.04, -4.11, 2.79]
  name: bed0-bush
- material: concrete
  rect: [2.31, 4.33, 0.01, 2.82]
  name: bed1-concrete-looks-bush
  look: bush
obstacles:
- kind: pole
  at: [1.47, -1.26]
- kind: bush
  at: [10.91, -0.5]
- kind: pole
  at: [3.29, 2.53]
lighting: {lux: 10000.0}
