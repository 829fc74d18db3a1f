# amco eval scenarios --random 100 --seed 0: course 50 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-050
description: random course 50 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 17.23, -4.68, 4.68]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [14.23, 1.13]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: gravel
  rect: [6.93, 9.81, -2.78, 1.58]
  name: bed0-gravel
- material: dirt
  rect: [4.09, 7.92, -1.53, 3.95]
  name: bed1-dirt
- material: grass
  rect: [4.95, 5.63, -1.53, 3.95]
  name: path1-grass
- material: dirt
  rect: [3.09, 7.81, 0.88, 2.89]
  name: bed2-dirt
- material: grass
  rect: [6.95, 9.1, -2.0, 4.23]
  name: bed3-grass
- material: concrete
  rect: [6.95, 9.1, 0.15, 1.11]
  name: path3-concrete
- material: mulch
  rect: [4.85, 7.65, -4.31, 1.62]
  name: bed4-mulch-looks-asphalt
  look: asphalt
obstacles: []
lighting: {lux: 10000.0}
