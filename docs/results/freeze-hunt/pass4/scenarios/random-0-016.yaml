# amco eval scenarios --random 100 --seed 0: course 16 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-016
description: random course 16 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 17.23, -4.14, 4.14]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [14.23, 0.91]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [2.91, 5.64, 1.35, 3.6]
  name: bed0-bush-looks-mulch
  look: mulch
- material: dirt
  rect: [3.03, 3.8, 1.35, 3.6]
  name: path0-dirt
- material: grass
  rect: [3.71, 9.67, -3.8, 3.48]
  name: bed1-grass-looks-sand
  look: sand
- material: bush
  rect: [3.71, 9.67, 2.27, 3.25]
  name: path1-bush
- material: grass
  rect: [7.57, 13.36, -3.52, 3.11]
  name: bed2-grass
- material: mud
  rect: [7.57, 13.36, 2.0, 2.8]
  name: path2-mud
- material: mud
  rect: [7.57, 10.47, 1.85, 2.65]
  name: path2-mud-corner
- material: bush
  rect: [8.33, 13.28, -4.02, 4.07]
  name: bed3-bush-looks-gravel
  look: gravel
- material: gravel
  rect: [8.33, 13.28, -1.66, -0.72]
  name: path3-gravel
- material: gravel
  rect: [8.33, 10.81, -0.31, 0.63]
  name: path3-gravel-corner
- material: dirt
  rect: [1.1, 3.73, -0.19, 3.99]
  name: bed4-dirt
- material: grass
  rect: [1.33, 2.34, -0.19, 3.99]
  name: path4-grass
- material: grass
  rect: [1.1, 2.42, 0.21, 1.22]
  name: path4-grass-corner
obstacles:
- kind: pole
  at: [1.32, -1.2]
lighting: {lux: 10000.0}
