# amco eval scenarios --random 100 --seed 0: course 46 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-046
description: random course 46 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.46, -4.05, 4.05]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [15.46, 0.87]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: sand
  rect: [3.38, 7.69, 0.46, 2.5]
  name: bed0-sand
- material: grass
  rect: [5.82, 6.5, 0.46, 2.5]
  name: path0-grass
- material: grass
  rect: [3.38, 5.54, 1.64, 2.32]
  name: path0-grass-corner
- material: rocks
  rect: [11.62, 13.93, -2.99, 2.96]
  name: bed1-rocks
- material: bush
  rect: [11.62, 13.93, -2.32, -1.35]
  name: path1-bush
- material: bush
  rect: [11.62, 12.78, -1.52, -0.55]
  name: path1-bush-corner
- material: sand
  rect: [4.66, 10.12, -3.39, 3.96]
  name: bed2-sand-looks-mud
  look: mud
- material: asphalt
  rect: [4.66, 10.12, -1.26, -0.07]
  name: path2-asphalt
- material: asphalt
  rect: [11.73, 14.98, -4.05, 4.05]
  name: bed3-asphalt
- material: mulch
  rect: [11.73, 14.98, -2.82, -2.08]
  name: path3-mulch
- material: mulch
  rect: [11.73, 13.36, -1.57, -0.82]
  name: path3-mulch-corner
obstacles:
- kind: tree
  at: [10.17, -1.05]
lighting:
  profile:
  - [0.62, 369.68]
  - [4.59, 66.86]
