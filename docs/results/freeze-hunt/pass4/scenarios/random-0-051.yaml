# amco eval scenarios --random 100 --seed 0: course 51 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-051
description: random course 51 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.77, -4.69, 4.69]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [11.77, -0.22]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: concrete
  rect: [2.7, 7.72, -3.17, -0.04]
  name: bed0-concrete
- material: gravel
  rect: [2.7, 7.72, -2.95, -1.92]
  name: path0-gravel
- material: dirt
  rect: [3.11, 7.54, -4.14, 0.34]
  name: bed1-dirt
- material: asphalt
  rect: [3.11, 7.54, -3.19, -2.46]
  name: path1-asphalt
- material: concrete
  rect: [5.7, 11.56, -4.06, -1.58]
  name: bed2-concrete-looks-mud
  look: mud
- material: dirt
  rect: [5.7, 11.56, -2.46, -1.82]
  name: path2-dirt
- material: dirt
  rect: [2.46, 6.3, -3.93, 4.56]
  name: bed3-dirt
- material: mud
  rect: [2.46, 6.3, -2.43, -1.55]
  name: path3-mud
- material: mud
  rect: [2.46, 4.38, 2.87, 3.76]
  name: path3-mud-corner
obstacles: []
lighting:
  profile:
  - [5.11, 460.59]
  - [5.73, 64.14]
