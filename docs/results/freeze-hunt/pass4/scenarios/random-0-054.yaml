# amco eval scenarios --random 100 --seed 0: course 54 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-054
description: random course 54 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 17.4, -3.35, 3.35]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [14.4, -1.41]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: gravel
  rect: [10.01, 13.89, -1.12, 1.56]
  name: bed0-gravel
- material: rocks
  rect: [5.03, 9.8, -1.21, 2.77]
  name: bed1-rocks-looks-sand
  look: sand
- material: gravel
  rect: [9.89, 13.46, -2.72, 3.09]
  name: bed2-gravel-looks-sand
  look: sand
- material: sand
  rect: [10.7, 11.83, -2.72, 3.09]
  name: path2-sand
- material: sand
  rect: [9.89, 11.67, -1.59, -0.45]
  name: path2-sand-corner
- material: gravel
  rect: [3.53, 9.5, -2.97, -0.12]
  name: bed3-gravel-looks-bush
  look: bush
- material: rocks
  rect: [11.54, 13.93, -3.18, 0.89]
  name: bed4-rocks-looks-concrete
  look: concrete
- material: grass
  rect: [11.96, 12.96, -3.18, 0.89]
  name: path4-grass
- material: grass
  rect: [11.54, 12.74, -1.32, -0.33]
  name: path4-grass-corner
obstacles:
- kind: boulder
  at: [11.55, 0.21]
- kind: bush
  at: [8.49, 1.97]
lighting: {lux: 10000.0}
