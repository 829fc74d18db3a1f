# amco eval scenarios --random 100 --seed 0: course 26 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-026
description: random course 26 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.83, -4.68, 4.68]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [15.83, 1.23]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: gravel
  rect: [8.14, 13.73, -4.58, 4.67]
  name: bed0-gravel
- material: bush
  rect: [8.14, 13.73, 1.36, 2.08]
  name: path0-bush
- material: rocks
  rect: [1.56, 7.22, -2.97, 2.48]
  name: bed1-rocks
- material: asphalt
  rect: [6.01, 7.01, -2.97, 2.48]
  name: path1-asphalt
- material: dirt
  rect: [8.89, 14.87, -2.58, -0.52]
  name: bed2-dirt
- material: mud
  rect: [8.89, 14.87, -1.86, -0.96]
  name: path2-mud
- material: sand
  rect: [9.02, 14.29, -0.8, 1.83]
  name: bed3-sand
- material: concrete
  rect: [9.02, 14.29, 1.19, 1.79]
  name: path3-concrete
- material: concrete
  rect: [9.02, 11.65, 0.91, 1.51]
  name: path3-concrete-corner
- material: dirt
  rect: [7.05, 12.8, 1.39, 3.66]
  name: bed4-dirt
obstacles:
- kind: bush
  at: [7.11, -2.28]
lighting: {lux: 10000.0}
