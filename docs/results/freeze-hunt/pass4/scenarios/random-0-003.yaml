# amco eval scenarios --random 100 --seed 0: course 3 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-003
description: random course 3 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.16, -4.72, 4.72]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [15.16, -0.84]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: dirt
  rect: [8.55, 11.74, -1.06, 3.32]
  name: bed0-dirt-looks-grass
  look: grass
- material: asphalt
  rect: [7.11, 11.28, 0.49, 4.1]
  name: bed1-asphalt
- material: dirt
  rect: [7.11, 11.28, 0.82, 1.62]
  name: path1-dirt
- material: dirt
  rect: [10.27, 14.99, -4.11, 1.71]
  name: bed2-dirt-looks-sand
  look: sand
- material: asphalt
  rect: [10.27, 14.99, -0.31, 0.55]
  name: path2-asphalt
- material: asphalt
  rect: [10.27, 12.63, -1.09, -0.24]
  name: path2-asphalt-corner
- material: sand
  rect: [4.07, 6.36, -3.84, 3.26]
  name: bed3-sand-looks-dirt
  look: dirt
obstacles:
- kind: pole
  at: [7.18, -1.45]
- kind: pole
  at: [4.19, 1.36]
lighting: {lux: 10000.0}
