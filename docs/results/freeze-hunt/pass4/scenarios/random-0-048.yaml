# amco eval scenarios --random 100 --seed 0: course 48 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-048
description: random course 48 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.24, -3.9, 3.9]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [15.24, -1.38]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: concrete
  rect: [9.39, 13.52, -3.63, 3.28]
  name: bed0-concrete
- material: bush
  rect: [11.1, 13.45, -2.38, 2.78]
  name: bed1-bush
- material: gravel
  rect: [8.49, 13.12, 0.23, 3.42]
  name: bed2-gravel-looks-asphalt
  look: asphalt
- material: sand
  rect: [8.49, 13.12, 1.63, 2.63]
  name: path2-sand
- material: sand
  rect: [8.49, 10.81, 2.03, 3.04]
  name: path2-sand-corner
- material: mulch
  rect: [6.81, 10.37, -3.79, 3.39]
  name: bed3-mulch
- material: dirt
  rect: [3.6, 6.51, -2.52, 3.62]
  name: bed4-dirt
- material: asphalt
  rect: [5.15, 6.08, -2.52, 3.62]
  name: path4-asphalt
- material: asphalt
  rect: [3.6, 5.05, 1.86, 2.78]
  name: path4-asphalt-corner
obstacles: []
lighting: {lux: 10000.0}
