# amco eval scenarios --random 100 --seed 0: course 10 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-010
description: random course 10 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.99, -3.41, 3.41]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [11.99, 0.4]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: dirt
  rect: [1.15, 5.6, 0.46, 3.4]
  name: bed0-dirt-looks-concrete
  look: concrete
- material: sand
  rect: [2.48, 3.55, 0.46, 3.4]
  name: path0-sand
- material: sand
  rect: [1.15, 3.38, 0.85, 1.92]
  name: path0-sand-corner
- material: mud
  rect: [4.95, 9.16, -3.39, 2.36]
  name: bed1-mud
- material: gravel
  rect: [2.29, 7.63, -2.83, 2.71]
  name: bed2-gravel-looks-grass
  look: grass
- material: mud
  rect: [1.6, 4.01, -1.75, 2.2]
  name: bed3-mud
- material: gravel
  rect: [1.07, 4.2, -1.79, 1.26]
  name: bed4-gravel
- material: sand
  rect: [1.58, 2.25, -1.79, 1.26]
  name: path4-sand
- material: sand
  rect: [1.07, 2.63, -0.91, -0.24]
  name: path4-sand-corner
obstacles:
- kind: bush
  at: [9.34, -2.35]
- kind: tree
  at: [8.89, -0.74]
- kind: pole
  at: [6.6, -1.1]
- kind: bush
  at: [2.78, -2.7]
lighting: {lux: 10000.0}
