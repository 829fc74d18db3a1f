# amco eval scenarios --random 100 --seed 0: course 15 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-015
description: random course 15 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.98, -3.58, 3.58]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [12.98, 0.99]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [7.87, 12.86, -2.87, 2.95]
  name: bed0-asphalt-looks-bush
  look: bush
- material: bush
  rect: [11.12, 12.12, -2.87, 2.95]
  name: path0-bush
- material: mulch
  rect: [4.5, 8.22, -0.53, 2.73]
  name: bed1-mulch-looks-asphalt
  look: asphalt
- material: concrete
  rect: [1.84, 6.84, -1.92, 2.61]
  name: bed2-concrete-looks-dirt
  look: dirt
- material: gravel
  rect: [4.83, 5.72, -1.92, 2.61]
  name: path2-gravel
obstacles:
- kind: bush
  at: [3.16, -0.26]
lighting: {lux: 10000.0}
