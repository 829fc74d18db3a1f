# amco eval scenarios --random 100 --seed 0: course 13 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-013
description: random course 13 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.62, -3.23, 3.23]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [12.62, -0.24]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: gravel
  rect: [3.92, 8.26, -2.4, 2.78]
  name: bed0-gravel
- material: grass
  rect: [8.42, 11.23, -1.92, 2.3]
  name: bed1-grass
- material: gravel
  rect: [1.16, 5.5, -2.2, 3.15]
  name: bed2-gravel
- material: gravel
  rect: [4.9, 10.24, -3.15, 2.3]
  name: bed3-gravel
- material: mulch
  rect: [5.82, 6.84, -3.15, 2.3]
  name: path3-mulch
obstacles: []
lighting: {lux: 10000.0}
