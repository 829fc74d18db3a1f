# amco eval scenarios --random 100 --seed 0: course 85 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-085
description: random course 85 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.85, -3.2, 3.2]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [11.85, 1.5]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mud
  rect: [2.34, 6.89, -1.53, 1.95]
  name: bed0-mud
- material: asphalt
  rect: [6.23, 8.7, -3.0, 3.12]
  name: bed1-asphalt
- material: bush
  rect: [3.63, 9.38, -1.48, 1.68]
  name: bed2-bush
- material: gravel
  rect: [3.63, 9.38, -0.26, 0.54]
  name: path2-gravel
- material: mud
  rect: [7.93, 11.37, -1.27, 2.03]
  name: bed3-mud
- material: mulch
  rect: [7.93, 11.37, -0.9, 0.08]
  name: path3-mulch
- material: gravel
  rect: [1.97, 4.1, -2.96, 1.46]
  name: bed4-gravel
- material: rocks
  rect: [1.97, 4.1, 0.22, 1.18]
  name: path4-rocks
- material: rocks
  rect: [1.97, 3.03, -0.86, 0.1]
  name: path4-rocks-corner
obstacles:
- kind: tree
  at: [5.2, 1.58]
- kind: pole
  at: [10.17, -2.4]
lighting: {lux: 10000.0}
