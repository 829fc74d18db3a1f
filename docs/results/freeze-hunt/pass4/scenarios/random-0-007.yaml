# amco eval scenarios --random 100 --seed 0: course 7 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-007
description: random course 7 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 11.31, -4.55, 4.55]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [8.31, 1.36]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: gravel
  rect: [2.85, 8.21, -1.22, 1.66]
  name: bed0-gravel
- material: mud
  rect: [1.16, 6.49, -0.73, 3.39]
  name: bed1-mud
- material: concrete
  rect: [4.3, 5.36, -0.73, 3.39]
  name: path1-concrete
- material: concrete
  rect: [1.16, 3.82, 2.27, 3.34]
  name: path1-concrete-corner
- material: dirt
  rect: [4.88, 8.23, -3.72, 2.12]
  name: bed2-dirt
- material: concrete
  rect: [1.31, 7.12, -4.4, 4.46]
  name: bed3-concrete
obstacles:
- kind: bush
  at: [1.94, -4.12]
- kind: pole
  at: [2.79, 1.73]
- kind: boulder
  at: [4.64, -4.0]
- kind: bush
  at: [4.22, -2.79]
lighting: {lux: 10000.0}
