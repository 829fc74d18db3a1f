# amco eval scenarios --random 100 --seed 0: course 11 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-011
description: random course 11 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.16, -3.35, 3.35]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [12.16, -0.43]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: asphalt
  rect: [4.7, 10.57, -3.24, 1.43]
  name: bed0-asphalt-looks-grass
  look: grass
- material: dirt
  rect: [5.2, 8.77, -3.27, 0.39]
  name: bed1-dirt
- material: sand
  rect: [5.34, 9.28, -2.86, 3.04]
  name: bed2-sand
- material: grass
  rect: [4.36, 10.12, -3.05, 2.88]
  name: bed3-grass-looks-bush
  look: bush
obstacles:
- kind: boulder
  at: [11.44, 1.23]
- kind: pole
  at: [10.54, 3.02]
lighting: {lux: 10000.0}
