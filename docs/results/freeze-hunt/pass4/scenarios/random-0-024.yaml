# amco eval scenarios --random 100 --seed 0: course 24 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-024
description: random course 24 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.18, -3.31, 3.31]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [11.18, -0.35]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [4.5, 10.38, -0.48, 2.4]
  name: bed0-asphalt
- material: concrete
  rect: [4.43, 8.28, -1.66, 1.49]
  name: bed1-concrete
- material: asphalt
  rect: [6.37, 7.3, -1.66, 1.49]
  name: path1-asphalt
- material: asphalt
  rect: [4.43, 6.36, 0.32, 1.25]
  name: path1-asphalt-corner
- material: rocks
  rect: [1.77, 7.21, -0.01, 2.17]
  name: bed2-rocks
- material: sand
  rect: [1.91, 2.81, -0.01, 2.17]
  name: path2-sand
- material: mud
  rect: [2.15, 7.84, -0.43, 3.03]
  name: bed3-mud
- material: asphalt
  rect: [2.15, 7.84, 1.84, 3.01]
  name: path3-asphalt
- material: asphalt
  rect: [2.15, 4.99, 0.98, 2.15]
  name: path3-asphalt-corner
- material: asphalt
  rect: [4.64, 9.94, -3.31, 0.49]
  name: bed4-asphalt-looks-bush
  look: bush
- material: dirt
  rect: [7.87, 8.84, -3.31, 0.49]
  name: path4-dirt
obstacles:
- kind: pole
  at: [7.69, -1.45]
- kind: bush
  at: [3.01, -1.79]
lighting: {lux: 10000.0}
