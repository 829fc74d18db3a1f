# amco eval scenarios --random 100 --seed 0: course 84 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-084
description: random course 84 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.16, -3.83, 3.83]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [9.16, 1.5]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: grass
  rect: [1.88, 6.82, -3.54, 0.39]
  name: bed0-grass-looks-rocks
  look: rocks
- material: mud
  rect: [4.17, 7.77, -3.75, 3.79]
  name: bed1-mud
- material: asphalt
  rect: [3.96, 8.15, -3.55, 2.4]
  name: bed2-asphalt-looks-gravel
  look: gravel
obstacles:
- kind: pole
  at: [7.81, 0.09]
lighting:
  profile:
  - [3.72, 214.05]
  - [5.35, 73.24]
