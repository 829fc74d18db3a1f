# amco eval scenarios --random 100 --seed 0: course 94 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-094
description: random course 94 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 13.66, -3.58, 3.58]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [10.66, -0.44]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: grass
  rect: [3.99, 6.34, -1.94, 1.95]
  name: bed0-grass
- material: rocks
  rect: [4.31, 6.8, -3.23, -1.04]
  name: bed1-rocks-looks-sand
  look: sand
- material: asphalt
  rect: [1.32, 6.64, -1.62, 3.55]
  name: bed2-asphalt
- material: dirt
  rect: [4.84, 10.21, -3.39, -0.08]
  name: bed3-dirt
obstacles:
- kind: bush
  at: [10.08, -2.92]
- kind: pole
  at: [10.45, 3.04]
- kind: boulder
  at: [10.33, 1.0]
lighting: {lux: 10000.0}
