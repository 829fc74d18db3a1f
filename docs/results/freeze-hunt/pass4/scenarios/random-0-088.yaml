# amco eval scenarios --random 100 --seed 0: course 88 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-088
description: random course 88 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.86, -4.88, 4.88]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [9.86, 1.86]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [4.95, 8.04, -2.2, 2.44]
  name: bed0-bush
- material: sand
  rect: [6.93, 7.56, -2.2, 2.44]
  name: path0-sand
- material: sand
  rect: [4.95, 6.49, 0.49, 1.12]
  name: path0-sand-corner
- material: grass
  rect: [3.14, 9.07, -4.03, 3.01]
  name: bed1-grass
- material: mud
  rect: [1.59, 3.88, -1.17, 2.61]
  name: bed2-mud-looks-rocks
  look: rocks
- material: mulch
  rect: [2.63, 3.79, -1.17, 2.61]
  name: path2-mulch
- material: bush
  rect: [1.74, 4.91, -3.91, 4.36]
  name: bed3-bush
- material: dirt
  rect: [1.74, 4.91, 0.91, 2.09]
  name: path3-dirt
obstacles:
- kind: pole
  at: [4.81, 3.57]
- kind: boulder
  at: [8.4, 2.51]
lighting: {lux: 10000.0}
