# amco eval scenarios --random 100 --seed 0: course 92 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-092
description: random course 92 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.69, -4.2, 4.2]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [12.69, 0.54]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: dirt
  rect: [4.91, 8.99, -4.08, 4.14]
  name: bed0-dirt
- material: grass
  rect: [4.01, 7.42, -2.84, 0.79]
  name: bed1-grass-looks-gravel
  look: gravel
- material: gravel
  rect: [4.01, 7.42, -0.49, 0.56]
  name: path1-gravel
- material: gravel
  rect: [4.01, 5.72, -0.81, 0.24]
  name: path1-gravel-corner
- material: sand
  rect: [6.07, 8.67, -3.49, 3.12]
  name: bed2-sand-looks-rocks
  look: rocks
- material: asphalt
  rect: [7.54, 8.23, -3.49, 3.12]
  name: path2-asphalt
- material: asphalt
  rect: [6.07, 7.37, -1.67, -0.98]
  name: path2-asphalt-corner
- material: rocks
  rect: [4.46, 9.95, -2.63, 2.82]
  name: bed3-rocks
- material: concrete
  rect: [3.06, 5.57, -2.69, 2.84]
  name: bed4-concrete-looks-mulch
  look: mulch
- material: mud
  rect: [4.09, 5.23, -2.69, 2.84]
  name: path4-mud
- material: mud
  rect: [3.06, 4.32, 0.95, 2.09]
  name: path4-mud-corner
obstacles:
- kind: tree
  at: [7.53, -0.91]
- kind: pole
  at: [6.41, -2.3]
- kind: boulder
  at: [9.82, -2.39]
- kind: bush
  at: [5.37, -1.93]
lighting:
  profile:
  - [4.46, 985.94]
  - [6.59, 97.63]
