# amco eval scenarios --random 100 --seed 0: course 14 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-014
description: random course 14 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.44, -3.32, 3.32]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [12.44, 1.15]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: dirt
  rect: [4.71, 9.63, -3.1, 2.63]
  name: bed0-dirt-looks-rocks
  look: rocks
- material: rocks
  rect: [4.02, 7.12, -1.34, 0.98]
  name: bed1-rocks
- material: bush
  rect: [4.02, 7.12, 0.18, 0.97]
  name: path1-bush
- material: bush
  rect: [4.02, 5.57, -0.04, 0.75]
  name: path1-bush-corner
- material: grass
  rect: [5.51, 8.29, -0.25, 2.69]
  name: bed2-grass-looks-rocks
  look: rocks
- material: sand
  rect: [5.51, 8.29, 0.93, 1.95]
  name: path2-sand
- material: sand
  rect: [5.51, 6.9, 1.37, 2.38]
  name: path2-sand-corner
- material: gravel
  rect: [1.6, 4.58, -2.98, 3.15]
  name: bed3-gravel-looks-dirt
  look: dirt
- material: mud
  rect: [1.6, 4.58, -2.54, -1.37]
  name: path3-mud
- material: mud
  rect: [1.6, 3.09, -2.27, -1.1]
  name: path3-mud-corner
- material: asphalt
  rect: [1.14, 6.6, -3.2, 1.33]
  name: bed4-asphalt-looks-sand
  look: sand
obstacles:
- kind: boulder
  at: [4.97, 0.82]
- kind: boulder
  at: [5.65, 0.76]
- kind: bush
  at: [9.43, -1.66]
- kind: pole
  at: [2.32, -2.05]
lighting:
  profile:
  - [0.25, 216.12]
  - [6.22, 84.23]
