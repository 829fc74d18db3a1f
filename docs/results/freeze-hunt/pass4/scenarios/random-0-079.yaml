# amco eval scenarios --random 100 --seed 0: course 79 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-079
description: random course 79 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.24, -4.78, 4.78]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [9.24, 0.54]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [1.34, 4.91, -2.79, 3.14]
  name: bed0-asphalt-looks-concrete
  look: concrete
- material: sand
  rect: [3.14, 8.52, -3.71, 2.02]
  name: bed1-sand
- material: gravel
  rect: [3.14, 8.52, -2.76, -1.59]
  name: path1-gravel
- material: gravel
  rect: [3.14, 5.83, -3.3, -2.13]
  name: path1-gravel-corner
- material: rocks
  rect: [4.78, 6.79, -2.11, 4.05]
  name: bed2-rocks-looks-mulch
  look: mulch
- material: dirt
  rect: [2.53, 8.5, -0.63, 4.42]
  name: bed3-dirt-looks-rocks
  look: rocks
- material: rocks
  rect: [2.53, 8.5, 1.85, 2.95]
  name: path3-rocks
- material: rocks
  rect: [2.53, 5.52, 2.63, 3.73]
  name: path3-rocks-corner
obstacles:
- kind: boulder
  at: [7.79, 2.26]
- kind: pole
  at: [3.27, -3.21]
- kind: bush
  at: [2.96, -1.74]
- kind: pole
  at: [6.36, -1.58]
lighting: {lux: 10000.0}
